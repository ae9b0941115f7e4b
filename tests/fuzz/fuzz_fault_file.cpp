// Fuzz target: a fault file (load_fault_file).
#include "config_file_fuzzer.hpp"
#include "fdi/config/fault_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fdi::fuzz::fuzz_config_file(data, size, "fault_file.yaml", [](const std::string& path) { fdi::load_fault_file(path); });
}
