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
  src/run_checks.cpp
  src/report_common.cpp
  src/report_json.cpp
  src/report_text.cpp
  src/report_html.cpp
  src/svg.cpp
  src/robot.cpp
  src/trajectory_generator.cpp
  src/worst_frame.cpp)
target_include_directories(mmmsim_validate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_validate PUBLIC mmmsim_core mmmsim_sim mmmsim_models mmmsim_retarget mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

# The worst-frame picture of the HTML report needs the offscreen renderer; without it the
# report says so and everything else works.
if(TARGET mmmsim_render)
  target_link_libraries(mmmsim_validate PRIVATE mmmsim_render opencv_core)
  target_compile_definitions(mmmsim_validate PRIVATE MMMSIM_HAVE_RENDER=1)
endif()

# The converter engineer's accuracy scoring lives in score/ when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/score/CMakeLists.txt)
  add_subdirectory(score)
endif()
