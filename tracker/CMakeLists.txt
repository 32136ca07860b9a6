# tracker: the seed's markerless stereo tracker (particle filter over the 14-DoF hmc configuration).
add_library(mmmsim_tracker
  src/hmc_body.cpp
  src/stereo_camera.cpp
  src/gradient_map.cpp
  src/skin_blobs.cpp
  src/skin_colour_split.cpp
  src/hand_tip.cpp
  src/common_view.cpp
  src/cut_planes.cpp
  src/partial_skin.cpp
  src/measurement.cpp
  src/synthetic_view.cpp
  src/arm_ik.cpp
  src/cues.cpp
  src/particle_filter.cpp
  src/tracker.cpp
  src/thread_pool.cpp
  src/sequence.cpp
  src/evaluation.cpp
  src/diagnostics.cpp
  src/overlay.cpp
)
target_include_directories(mmmsim_tracker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_tracker PUBLIC mmmsim_core Eigen3::Eigen ${OpenCV_LIBS} PRIVATE nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
target_include_directories(mmmsim_tracker PUBLIC ${OpenCV_INCLUDE_DIRS})
# The hmc description and the MMM limits come from the models library.
target_sources(mmmsim_tracker PRIVATE src/hmc_from_models.cpp)
target_link_libraries(mmmsim_tracker PUBLIC mmmsim_models)
