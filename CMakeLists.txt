cmake_minimum_required(VERSION 3.25)
project(mmmsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (python/), a shared object, as well as the CLI.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MMMSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MMMSIM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MMMSIM_BENCH "Build the Google Benchmark programs in bench/" ON)

add_compile_options(-Wall -Wextra)
if(MMMSIM_SANITIZE)
  # -O1: unoptimised Eigen code under ASan is ~50× slower (the tracker and fitting tests would
  # take many minutes); -O1 keeps exact ASan/UBSan reports. Assertions stay on (Debug).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from a Debian 12 package (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(Ceres REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# Where the test suite finds the real captures of others (never copied into the tree).
set(MMMSIM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder beside the checkout")
set(MMMSIM_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

# One library per folder; each folder's CMakeLists.txt says what it builds.
foreach(lib core models converters sim recognition validate scenarios tracker batch)
  if(EXISTS "${CMAKE_SOURCE_DIR}/${lib}/CMakeLists.txt")
    add_subdirectory(${lib})
  endif()
endforeach()
add_subdirectory(cli)

enable_testing()
add_subdirectory(tests)
add_subdirectory(python)  # import mmmsim, and its pytest suite
if(MMMSIM_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(MMMSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
