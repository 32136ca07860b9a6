# The Python package `mmmsim`: python/mmmsim/ (pure Python: re-exports, docstrings, stubs) and
# its C++ extension `mmmsim._mmmsim` (python/src/), built over the libraries, never over the CLI.
# The build assembles the importable package in build/python/mmmsim/ (the .py/.pyi files copied,
# the extension beside them): PYTHONPATH=build/python is all a user or the tests need.
#
# Debian's python3 carries python3-numpy and python3-pytest; an interpreter earlier on PATH
# (pyenv, a venv) usually does not, so Debian's is used unless Python3_EXECUTABLE is given.
if(MMMSIM_SANITIZE)
  # An ASan-instrumented extension loads only into an ASan interpreter (the runtime must come first).
  message(STATUS "python/: not built with MMMSIM_SANITIZE (the C++ tests cover the libraries there)")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(MMMSIM_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/mmmsim)
file(GLOB MMMSIM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (the libraries are not LTO objects; it only slowed the link).
pybind11_add_module(_mmmsim NO_EXTRAS ${MMMSIM_PY_SOURCES})
target_compile_definitions(_mmmsim PRIVATE MMMSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(_mmmsim PRIVATE mmmsim_core mmmsim_models mmmsim_sim mmmsim_render mmmsim_converters
                      mmmsim_validate mmmsim_adapt_pipeline mmmsim_tracker
                      nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc)
set_target_properties(_mmmsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MMMSIM_PY_DIR})
# The static libraries' symbols stay inside the module: calls between them bind directly instead
# of through the PLT (the f2 loop calls many small out-of-line functions), and they cannot clash
# with another extension's (e.g. the official mujoco package's).
target_link_options(_mmmsim PRIVATE -Wl,--exclude-libs,ALL)

file(GLOB MMMSIM_PY_PACKAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mmmsim/*.py ${CMAKE_CURRENT_SOURCE_DIR}/mmmsim/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/mmmsim/py.typed)
set(copied "")
foreach(src ${MMMSIM_PY_PACKAGE})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${MMMSIM_PY_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${MMMSIM_PY_DIR}/${name}
                     DEPENDS ${src} COMMENT "mmmsim package: ${name}")
  list(APPEND copied ${MMMSIM_PY_DIR}/${name})
endforeach()
add_custom_target(mmmsim_python ALL DEPENDS ${copied} _mmmsim)

# The pytest suite, in the same CTest run as the C++ tests; everything it needs comes from here.
# Under the display wrapper because render_stereo opens a GL context (GLFW with DISPLAY, else EGL).
add_test(NAME python.pytest
         COMMAND ${MMMSIM_SOURCE_DIR}/scripts/with_display.sh ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python.pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
  "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MMMSIM_CLI=$<TARGET_FILE:mmmsim>;MMMSIM_SHARED_DIR=${MMMSIM_SHARED_DIR};MMMSIM_SOURCE_DIR=${MMMSIM_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
