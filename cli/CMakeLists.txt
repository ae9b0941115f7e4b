# fdibench, the command line: it parses, calls the engine (campaign/) and prints. CLI11 is its own
# and nothing below it includes CLI/CLI.hpp.
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

file(GLOB_RECURSE fdi_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(fdibench ${fdi_cli_sources})
target_include_directories(fdibench PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fdibench PRIVATE fdi_plots fdi_runner fdi_store fdi_config fdi_recorded fdi_parsing fdi_analysis
  fdi_estimators fdi_models CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
