# BVH: reader, forward kinematics, BVH → MMM (skeleton-mapping files in mappings/, embedded at
# build time) and the MMM → BVH writer. The MMM side (zero-pose geometry, forward kinematics)
# comes from models/ (buildMmm); angle-branch choice is shared with kitxml (nearestEulerAngles).
foreach(mapping mmm cmu threejs mixamo hips)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/mappings/${mapping}.json MMMSIM_BVH_MAPPING_${mapping})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mappings/${mapping}.json)
endforeach()
configure_file(src/embedded_mappings.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_mappings.cpp @ONLY)

add_library(mmmsim_bvh
  src/bvh_read.cpp
  src/bvh_fk.cpp
  src/bvh_mapping.cpp
  src/mmm_geometry.cpp
  src/reduced_joints.cpp
  src/bvh_to_mmm.cpp
  src/mmm_to_bvh.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_mappings.cpp)
target_include_directories(mmmsim_bvh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mmmsim_bvh PUBLIC mmmsim_core mmmsim_kitxml mmmsim_models PRIVATE nlohmann_json::nlohmann_json)
