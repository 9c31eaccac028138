# demir_campaign: the generator, time bound, achievability oracle, checked run and report of
# `demir campaign` (docs/reliability.md). The command itself is tools/cli/commands/campaign.cpp.
add_library(demir_campaign STATIC
  src/checked_run.cpp src/generator.cpp src/oracle.cpp src/report.cpp src/run_files.cpp src/time_bound.cpp)
target_include_directories(demir_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(demir_campaign PUBLIC demir::demir nlohmann_json::nlohmann_json)
demir_warnings(demir_campaign)
