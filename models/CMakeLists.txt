# models: one kinematic-model description type, the MMM / ARMAR-III / HMC builders, the MJCF
# writer (tinyxml2), robot profiles, the allowed-collision list (MuJoCo narrow phase) and a
# pure-Eigen forward kinematics.

# The shipped ARMAR-III profile is embedded so the library works without the source tree; the
# file stays the editable original (re-run cmake after editing it to change the default).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/profiles/armar3.json MMMSIM_ARMAR3_PROFILE_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/profiles/armar3.json)
configure_file(src/embedded_profiles.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_profiles.cpp @ONLY)
# The shipped robot definitions, embedded the same way: every models/robots/*.json, keyed by its
# file name (adding a robot adds a file, no code).
file(GLOB MMMSIM_ROBOT_DEFINITION_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.json)
list(SORT MMMSIM_ROBOT_DEFINITION_FILES)
set(MMMSIM_ROBOT_DEFINITIONS "")
foreach(definition_file ${MMMSIM_ROBOT_DEFINITION_FILES})
  get_filename_component(definition_name ${definition_file} NAME_WE)
  file(READ ${definition_file} definition_text)
  string(APPEND MMMSIM_ROBOT_DEFINITIONS "      {\"${definition_name}\", R\"mmmsim_json(${definition_text})mmmsim_json\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${definition_file})
endforeach()
configure_file(src/embedded_robots.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_robots.cpp @ONLY)

add_library(mmmsim_models
  src/model_description.cpp
  src/mjcf_writer.cpp
  src/forward_kinematics.cpp
  src/mmm_model.cpp
  src/mmm_markers.cpp
  src/armar3_model.cpp
  src/hmc_model.cpp
  src/robot_profile.cpp
  src/allowed_collisions.cpp
  src/mujoco_compile.cpp
  src/model_files.cpp
  src/robot_definition.cpp
  src/mjcf_floating_base.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_profiles.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_robots.cpp)
target_include_directories(mmmsim_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mmmsim_models
  PUBLIC mmmsim_core Eigen3::Eigen mujoco::mujoco
  PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json fmt::fmt)
