// Fuzz target: a sensor-suite file (load_sensor_file).
#include "config_file_fuzzer.hpp"
#include "fdi/config/sensor_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fdi::fuzz::fuzz_config_file(data, size, "sensor_file.yaml", [](const std::string& path) { fdi::load_sensor_file(path); });
}
