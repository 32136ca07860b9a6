# scenarios: scenario files (data/), their loader, minimum-jerk synthesis, the runner that
# converts, checks and compares with the expected verdict, and the labelled action library for
# recognition (data/ and actions/ under random variation).
add_library(mmmsim_scenarios
  src/min_jerk.cpp
  src/scenario.cpp
  src/runner.cpp
  src/stereo_suite.cpp
  src/action_library.cpp)
target_include_directories(mmmsim_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_scenarios PUBLIC mmmsim_core mmmsim_validate nlohmann_json::nlohmann_json PRIVATE mmmsim_retarget mmmsim_recognition fmt::fmt)
