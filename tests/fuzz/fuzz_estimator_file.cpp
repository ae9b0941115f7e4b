// Fuzz target: an estimators file (load_estimator_file).
#include "config_file_fuzzer.hpp"
#include "fdi/config/estimator_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fdi::fuzz::fuzz_config_file(data, size, "estimator_file.yaml", [](const std::string& path) { fdi::load_estimator_file(path); });
}
