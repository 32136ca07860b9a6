# markerfit: fitting the MMM model to C3D marker trajectories (SPEC §5, markers → MMM) with a bounded
# LM (or Ceres) and MuJoCo Jacobians. Marker-set mapping files in markersets/ are embedded at build time.
foreach(set cmu kit)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/markersets/${set}.txt MMMSIM_MARKERSET_${set})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/markersets/${set}.txt)
endforeach()
configure_file(src/embedded_markersets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_markersets.cpp @ONLY)

add_library(mmmsim_markerfit
  src/marker_set.cpp
  src/frame_solver.cpp
  src/lm_solver.cpp
  src/ceres_solver.cpp
  src/rigid_init.cpp
  src/capture_markers.cpp
  src/height_estimate.cpp
  src/fit_capture.cpp
  src/fit_report.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_markersets.cpp)
target_include_directories(mmmsim_markerfit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mmmsim_markerfit PUBLIC mmmsim_core mmmsim_c3d mmmsim_models mmmsim_sim mmmsim_solve Eigen3::Eigen
  PRIVATE Ceres::ceres mujoco::mujoco nlohmann_json::nlohmann_json fmt::fmt)
