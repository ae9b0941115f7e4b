// Fuzz target: a campaign file and every file it names, read and checked as fdibench validate does (load_campaign).
#include "config_file_fuzzer.hpp"
#include "fdi/runner/loaded_campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fdi::fuzz::fuzz_config_file(data, size, "campaign_file.yaml", [](const std::string& path) { fdi::load_campaign(path); });
}
