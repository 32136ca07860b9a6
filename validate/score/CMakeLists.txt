# mmmsim_score: converter accuracy scored in MuJoCo (mmmsim score). Owned by the converter engineer.
add_library(mmmsim_score src/converter_score.cpp src/robot_score.cpp src/summary.cpp)
target_include_directories(mmmsim_score PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_score PUBLIC mmmsim_retarget mmmsim_robot_retarget mmmsim_sim mmmsim_models mmmsim_core mujoco::mujoco Eigen3::Eigen)
