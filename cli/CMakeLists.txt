# fdibench, the command line: it parses, calls the engine (campaign/) and prints. CLI11 is its own
# and nothing below it includes CLI/CLI.hpp.
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

file(GLOB_RECURSE fdi_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(fdibench ${fdi_cli_sources})
target_include_directories(fdibench PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
# One compilation unit: CLI11 is header-only and was parsed and instantiated once per command file
# (156 s of a clean build's CPU for nine files, 36 s as one unit). A helper's name in a command
# file's anonymous namespace is therefore unique among the command files.
set_target_properties(fdibench PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(fdibench PRIVATE fdi_plots fdi_runner fdi_store fdi_config fdi_recorded fdi_parsing fdi_analysis
  fdi_estimators fdi_models CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
