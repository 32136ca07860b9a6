# validate: the pre-flight checker. One Check interface, one file per check, check() composes
# them; JSON, HTML and text reports.
add_library(mmmsim_validate
  src/reason_code.cpp
  src/trajectory.cpp
  src/limits.cpp
  src/violation_log.cpp
  src/joint_limit_check.cpp
  src/velocity_check.cpp
  src/acceleration_check.cpp
  src/jump_check.cpp
  src/nonfinite_check.cpp
  src/timestamp_check.cpp
  src/start_state_check.cpp
  src/collision_probe.cpp
  src/self_collision_check.cpp
  src/ground.cpp
  src/ground_track.cpp
  src/ground_penetration_check.cpp
  src/floating_check.cpp
  src/foot_skating_check.cpp
  src/nnls.cpp
  src/support_polygon.cpp
  src/dynamics_track.cpp
  src/torque_limit_check.cpp
  src/balance_check.cpp
  src/run_checks.cpp
  src/report_common.cpp
  src/report_json.cpp
  src/report_text.cpp
  src/report_html.cpp
  src/report_dynamics.cpp
  src/svg.cpp
  src/robot.cpp
  src/check_on_robot.cpp
  src/trajectory_generator.cpp
  src/worst_frame.cpp)
target_include_directories(mmmsim_validate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The safety gate links neither a renderer nor a converter: the worst-frame picture is rendered by
# the caller (cli/report_pictures.cpp), MMM motions are converted by the caller.
target_link_libraries(mmmsim_validate PUBLIC mmmsim_core mmmsim_sim mmmsim_models mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

# The converter engineer's accuracy scoring lives in score/ when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/score/CMakeLists.txt)
  add_subdirectory(score)
endif()

# adapt's pipeline and reports (needs the converters' adapt stages).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/adapt/CMakeLists.txt AND TARGET mmmsim_adapt)
  add_subdirectory(adapt)
endif()
