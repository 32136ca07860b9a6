# libFuzzer targets under ASan/UBSan. Configure with -DMMMSIM_FUZZ=ON and clang
# (-DCMAKE_CXX_COMPILER=clang++-14); scripts/fuzz.sh does both in build-fuzz/ and runs a target.
# Adding a target is one line: mmmsim_fuzzer(fuzz_<x> LIBS <libraries under test> [SEEDS <file>.cpp])
# builds fuzz_<x>.cpp (defining LLVMFuzzerTestOneInput); SEEDS optionally builds fuzz_<x>_seeds,
# a program `fuzz_<x>_seeds SHARED_DATA_DIR OUT_DIR` that scripts/fuzz.sh runs to make small seeds.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MMMSIM_FUZZ needs clang with libFuzzer: -DCMAKE_CXX_COMPILER=clang++-14")
endif()
set(MMMSIM_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

function(mmmsim_fuzzer name)
  cmake_parse_arguments(F "" "SEEDS" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${MMMSIM_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${MMMSIM_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  # Coverage feedback and sanitizers inside the code under test, not only in the harness.
  foreach(lib ${F_LIBS} mmmsim_core)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${MMMSIM_FUZZ_SANITIZERS})
  endforeach()
  if(F_SEEDS)
    add_executable(${name}_seeds ${F_SEEDS})
    target_link_options(${name}_seeds PRIVATE ${MMMSIM_FUZZ_SANITIZERS})
    target_link_libraries(${name}_seeds PRIVATE ${F_LIBS})
  endif()
endfunction()

mmmsim_fuzzer(fuzz_c3d LIBS mmmsim_c3d SEEDS fuzz_c3d_seeds.cpp)
mmmsim_fuzzer(fuzz_bvh LIBS mmmsim_bvh SEEDS fuzz_bvh_seeds.cpp)
mmmsim_fuzzer(fuzz_kitxml LIBS mmmsim_kitxml SEEDS fuzz_kitxml_seeds.cpp)
