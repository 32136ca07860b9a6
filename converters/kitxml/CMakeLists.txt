# KIT MMM XML (legacy) reader and writer, and the KIT ↔ MMM mapping (root rotation convention,
# dropped and missing joints). tinyxml2 parses and prints the XML.
add_library(mmmsim_kitxml
  src/kit_xml_read.cpp
  src/kit_xml_write.cpp
  src/kit_root_rotation.cpp
  src/kit_mmm.cpp)
target_include_directories(mmmsim_kitxml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_kitxml PUBLIC mmmsim_core PRIVATE tinyxml2::tinyxml2)
