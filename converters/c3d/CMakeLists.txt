# mmmsim_c3d: our own C3D reader and writer (no Debian package reads C3D). See README.md.
add_library(mmmsim_c3d
  src/byte_codec.cpp
  src/parameters.cpp
  src/parameter_section.cpp
  src/capture.cpp
  src/reader.cpp
  src/writer.cpp
  src/subjects.cpp)
target_include_directories(mmmsim_c3d PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_c3d PUBLIC mmmsim_core Eigen3::Eigen)
