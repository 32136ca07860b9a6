# adapt: the stages of `mmmsim adapt` (a human motion → an ARMAR-III trajectory that passes
# `mmmsim check`). Timing (stage 3): stretch re-timing and the keep-mode limit smoother.
add_library(mmmsim_adapt
  src/rate_limits.cpp
  src/pchip_path.cpp
  src/path_plan.cpp
  src/time_parameterization.cpp
  src/window_projection.cpp
  src/limit_smoother.cpp)
target_include_directories(mmmsim_adapt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mmmsim_adapt PUBLIC mmmsim_core Eigen3::Eigen)
