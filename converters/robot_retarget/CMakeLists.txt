# robot_retarget: generic retargeting MMM → any robot given by its definition (G1 first): per frame
# a bounded least-squares problem (segment orientations, scaled landmark positions, pinned stance
# feet) in the robot's joints, solved with the project's LM (solve), MuJoCo kinematics (sim).
file(GLOB MMMSIM_ROBOT_RETARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmmsim_robot_retarget ${MMMSIM_ROBOT_RETARGET_SOURCES})
target_include_directories(mmmsim_robot_retarget PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mmmsim_robot_retarget PUBLIC mmmsim_core mmmsim_models mmmsim_sim Eigen3::Eigen
                      PRIVATE mmmsim_solve mujoco::mujoco)
