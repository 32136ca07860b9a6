# retarget: the converter modules f1 (HMC ↔ MMM), f2 (MMM ↔ ARMAR-III), f3 (task space 6D → MMM
# arm) and the general three-axis orientation solver they share.
set(MMMSIM_RETARGET_SOURCES
  src/three_axis_solver.cpp
  src/f1_hmc.cpp
  src/layout_ranges.cpp
  src/armar_correspondence.cpp
  src/f2_mmm_to_armar.cpp
  src/f2_armar_to_mmm.cpp
  src/soechting_flanders.cpp
  src/f3_task6d.cpp
  src/vector_math.cpp
  src/robot_motion.cpp)
add_library(mmmsim_retarget ${MMMSIM_RETARGET_SOURCES})
target_include_directories(mmmsim_retarget PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_retarget PUBLIC mmmsim_core mmmsim_models Eigen3::Eigen)

# glibc's vector math library (libc6-dev) for the batched sin/cos/atan2 of the f2 hot path;
# without it (other C libraries, other CPUs) vector_math.cpp loops over the scalar functions.
include(CheckLibraryExists)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  check_library_exists(mvec _ZGVbN2vv_atan2 "" MMMSIM_HAVE_LIBMVEC)
endif()
if(MMMSIM_HAVE_LIBMVEC)
  target_link_libraries(mmmsim_retarget PRIVATE mvec)
  set_property(SOURCE src/vector_math.cpp APPEND PROPERTY COMPILE_DEFINITIONS MMMSIM_HAVE_LIBMVEC)
endif()
