# mmmsim_render: offscreen rendering (GLFW hidden window or EGL surfaceless), pinhole cameras,
# stereo scenes and scenarios, the sequence writer behind `mmmsim render`, and the viewer.
file(GLOB MMMSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mmmsim_render ${MMMSIM_RENDER_SOURCES})
target_include_directories(mmmsim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_render
  PUBLIC mmmsim_sim mmmsim_models mmmsim_core mujoco::mujoco Eigen3::Eigen opencv_core
  PRIVATE glfw opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_videoio
          tinyxml2::tinyxml2 nlohmann_json::nlohmann_json fmt::fmt ${CMAKE_DL_LIBS})
