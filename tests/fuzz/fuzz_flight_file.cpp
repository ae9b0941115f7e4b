// Fuzz target: a flight file (load_flight_file): simulated, or recorded with its column map and CSV.
#include "config_file_fuzzer.hpp"
#include "fdi/config/flight_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fdi::fuzz::fuzz_config_file(data, size, "flight_file.yaml", [](const std::string& path) { fdi::load_flight_file(path); });
}
