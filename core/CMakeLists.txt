# core: rotations, joint layouts, motions and the seed's text format. No MuJoCo here.
add_library(mmmsim_core
  src/error.cpp
  src/rotation.cpp
  src/joint_layout.cpp
  src/motion.cpp
  src/motion_text.cpp
  src/min_jerk.cpp
  src/progress_bar.cpp
  src/atomic_file.cpp
  src/convex_polygon.cpp)
target_include_directories(mmmsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_core PUBLIC Eigen3::Eigen)
