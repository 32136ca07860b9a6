# One GoogleTest program per unit (test_<unit>.cpp). Tests that read the real captures of others
# get MMMSIM_SHARED_DIR; tests that need a display are registered with xvfb-run.
include(GoogleTest)

# mmmsim_test(NAME LIBS lib... [DISPLAY])
function(mmmsim_test name)
  cmake_parse_arguments(T "DISPLAY" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE
    MMMSIM_SHARED_DIR="${MMMSIM_SHARED_DIR}" MMMSIM_SOURCE_DIR="${MMMSIM_SOURCE_DIR}"
    MMMSIM_CLI="$<TARGET_FILE:mmmsim>")
  if(T_DISPLAY)
    # The wrapper uses the display that scripts/test.sh starts, or a private Xvfb.
    set_property(TARGET ${name} PROPERTY CROSSCOMPILING_EMULATOR "${MMMSIM_SOURCE_DIR}/scripts/with_display.sh")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
  add_dependencies(${name} mmmsim)
endfunction()

mmmsim_test(test_rotation LIBS mmmsim_core)
mmmsim_test(test_joint_layout LIBS mmmsim_core)
mmmsim_test(test_motion_text LIBS mmmsim_core)
mmmsim_test(test_cli_info LIBS mmmsim_core)

# Further units register below, one line each.
mmmsim_test(test_three_axis_solver LIBS mmmsim_retarget)
mmmsim_test(test_f1_hmc LIBS mmmsim_retarget)
mmmsim_test(test_kitxml LIBS mmmsim_kitxml)
mmmsim_test(test_kitxml_root LIBS mmmsim_kitxml)
mmmsim_test(test_check_joint_limit LIBS mmmsim_validate)
mmmsim_test(test_check_velocity LIBS mmmsim_validate)
mmmsim_test(test_check_acceleration LIBS mmmsim_validate)
mmmsim_test(test_check_jump LIBS mmmsim_validate)
mmmsim_test(test_check_self_collision LIBS mmmsim_validate)
mmmsim_test(test_check_nonfinite LIBS mmmsim_validate)
mmmsim_test(test_check_timestamp LIBS mmmsim_validate)
mmmsim_test(test_check_start_state LIBS mmmsim_validate)
mmmsim_test(test_check_compose LIBS mmmsim_validate)
mmmsim_test(test_bvh_read LIBS mmmsim_bvh)
mmmsim_test(test_report_json LIBS mmmsim_validate)
mmmsim_test(test_report_html LIBS mmmsim_validate)
