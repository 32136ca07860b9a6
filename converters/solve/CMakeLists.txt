# solve: the project's one bounded nonlinear least-squares solver (header-only template), used by
# marker fitting and adapt's retargeting.
add_library(mmmsim_solve INTERFACE)
target_include_directories(mmmsim_solve INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_solve INTERFACE Eigen3::Eigen)
