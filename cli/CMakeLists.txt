# The mmmsim command line: one cmd_*.cpp per subcommand, each a thin layer over a library.
file(GLOB MMMSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(mmmsim main.cpp check_args.cpp check_command.cpp batch_command.cpp report_pictures.cpp ${MMMSIM_CLI_SOURCES})
target_compile_definitions(mmmsim PRIVATE MMMSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(mmmsim PRIVATE mmmsim_core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
foreach(lib mmmsim_models mmmsim_converters mmmsim_sim mmmsim_render mmmsim_validate mmmsim_score mmmsim_adapt_pipeline mmmsim_scenarios mmmsim_tracker mmmsim_batch mmmsim_recognition)
  if(TARGET ${lib})
    target_link_libraries(mmmsim PRIVATE ${lib})
  endif()
endforeach()

# The default recognition model, trained on the generated action library (fixed seed) right after
# mmmsim is built, beside the executable (where `mmmsim recognize` looks without --model).
if(TARGET mmmsim_recognition)
  add_custom_command(TARGET mmmsim POST_BUILD
    COMMAND mmmsim recognize train --library 1 --per-class 30
            --actions ${CMAKE_SOURCE_DIR}/scenarios/data --actions ${CMAKE_SOURCE_DIR}/scenarios/actions
            --out $<TARGET_FILE_DIR:mmmsim>/recognition_default_model.json
    COMMENT "Training the default recognition model (action library, seed 1)")
endif()
