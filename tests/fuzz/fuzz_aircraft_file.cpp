// Fuzz target: an aircraft file (load_aircraft_file).
#include "config_file_fuzzer.hpp"
#include "fdi/config/aircraft_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fdi::fuzz::fuzz_config_file(data, size, "aircraft_file.yaml", [](const std::string& path) { fdi::load_aircraft_file(path); });
}
