# BVH: reader, forward kinematics, BVH → MMM (skeleton-mapping files in mappings/) and the
# MMM → BVH writer. The MMM side (zero-pose geometry, forward kinematics) comes from models/.
add_library(mmmsim_bvh
  src/bvh_read.cpp
  src/bvh_fk.cpp)
target_include_directories(mmmsim_bvh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_bvh PUBLIC mmmsim_core)
