# Motions in and out in any file format by name or extension (text in any layout, KIT XML, BVH),
# and joint layouts by name: the one dispatcher the CLI, batch and Python share.
add_library(mmmsim_motion_io src/motion_io.cpp src/layout_names.cpp)
target_include_directories(mmmsim_motion_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_motion_io PUBLIC mmmsim_core PRIVATE mmmsim_models mmmsim_bvh mmmsim_kitxml)
