# converters: file formats of others (C3D, BVH, KIT MMM XML) and the converter modules (f1, f2,
# f3, markers → MMM). Each part is its own target; mmmsim_converters links all that exist.
set(MMMSIM_CONVERTER_PARTS c3d bvh kitxml motion_io solve retarget markerfit adapt robot_retarget)
add_library(mmmsim_converters INTERFACE)
foreach(part ${MMMSIM_CONVERTER_PARTS})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
    target_link_libraries(mmmsim_converters INTERFACE mmmsim_${part})
  endif()
endforeach()
