# adapt: the stages of `mmmsim adapt` (human MMM motion → an ARMAR-III trajectory the robot can run).
add_library(mmmsim_adapt
  src/butterworth.cpp
  src/euler_quaternion.cpp
  src/joint_filters.cpp
  src/capture_filter.cpp)
target_include_directories(mmmsim_adapt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# mmmsim_retarget for solution_choice.hpp (the one rule for picking Euler solutions) and the batched
# trigonometry of vector_math.hpp.
target_link_libraries(mmmsim_adapt PUBLIC mmmsim_core Eigen3::Eigen PRIVATE mmmsim_retarget fmt::fmt)
