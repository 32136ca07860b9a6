# adapt: the stages of `mmmsim adapt` (human capture → a trajectory the robot can run), each a
# function of (motion, robot, options) → (motion, stage report): capture-noise filter, constrained
# retargeting, timing. The pipeline with the re-check lives in validate/adapt (it needs the gate).
add_library(mmmsim_adapt
  src/constrained_retarget.cpp
  src/retarget_path.cpp)
target_include_directories(mmmsim_adapt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mmmsim_adapt PUBLIC mmmsim_core mmmsim_sim mmmsim_solve Eigen3::Eigen mujoco::mujoco)
