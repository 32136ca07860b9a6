# mmmsim_adapt_pipeline: `mmmsim adapt`'s pipeline (the stages of converters/adapt, then the
# re-check with the unchanged checker) and its reports. Above validate: the gate is its last stage.
add_library(mmmsim_adapt_pipeline src/adapt.cpp src/adapt_definition.cpp src/adapt_steps.cpp src/robot_setup.cpp src/adapt_report_json.cpp src/adapt_report_html.cpp)
target_include_directories(mmmsim_adapt_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mmmsim_adapt_pipeline PUBLIC mmmsim_adapt mmmsim_validate mmmsim_score mmmsim_retarget mmmsim_robot_retarget nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
