# batch: many items in one process (or one Slurm array task): items from a list or a folder,
# stable-hash shards, resume by content hash, JSON-lines results, merge into summary.json/.html.
# The per-item work is a callback (cli/cmd_batch.cpp supplies it), so this library knows no command;
# validate only for the reports' HTML escaping.
add_library(mmmsim_batch src/items.cpp src/result_log.cpp src/runner.cpp src/merge.cpp src/summary_html.cpp)
target_include_directories(mmmsim_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mmmsim_batch PUBLIC mmmsim_core nlohmann_json::nlohmann_json PRIVATE mmmsim_validate fmt::fmt Threads::Threads)
