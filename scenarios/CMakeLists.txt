# scenarios: scenario files (data/), their loader, minimum-jerk synthesis and the runner that
# converts, checks and compares with the expected verdict.
add_library(mmmsim_scenarios
  src/min_jerk.cpp
  src/scenario.cpp
  src/runner.cpp
  src/stereo_suite.cpp)
target_include_directories(mmmsim_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_scenarios PUBLIC mmmsim_core mmmsim_validate nlohmann_json::nlohmann_json PRIVATE mmmsim_retarget fmt::fmt)
