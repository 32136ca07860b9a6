# adapt: the stages of `mmmsim adapt` (human capture → a trajectory the robot can run), each a
# function of (motion, robot, options) → (motion, stage report): capture-noise filter (stage 1),
# constrained retargeting (stage 2), timing (stage 3: stretch re-timing, keep-mode smoother). The
# pipeline with the re-check lives in validate/adapt (it needs the gate).
file(GLOB MMMSIM_ADAPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmmsim_adapt ${MMMSIM_ADAPT_SOURCES})
target_include_directories(mmmsim_adapt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# mmmsim_retarget for solution_choice.hpp (the one rule for picking Euler solutions) and the batched
# trigonometry of vector_math.hpp (the filter).
target_link_libraries(mmmsim_adapt PUBLIC mmmsim_core mmmsim_sim mmmsim_solve Eigen3::Eigen mujoco::mujoco PRIVATE mmmsim_retarget fmt::fmt)
