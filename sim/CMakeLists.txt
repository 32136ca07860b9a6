# sim: compiled MuJoCo models (sim::Model, immutable), per-run state (sim::Data) and the
# layout <-> qpos permutation (sim::QposMap). Rendering lives in render/ (target mmmsim_render).
add_library(mmmsim_sim
  src/model.cpp
  src/qpos_map.cpp
  src/contact_tuning.cpp
  src/self_distance.cpp)
target_include_directories(mmmsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_sim PUBLIC mmmsim_models mmmsim_core mujoco::mujoco Eigen3::Eigen)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
