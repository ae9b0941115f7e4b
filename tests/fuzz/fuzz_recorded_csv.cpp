// Fuzz target: a recorded flight's CSV (csv_reader, the column map's conversions and the checks of
// a recorded truth or measurements), read through one of three fixed flight files: a truth with
// the default map, a truth whose map renames and converts columns, and measurements with gaps and
// every `fresh` rule. The first byte picks the flight file; the rest is the CSV. (The maps
// themselves are fuzzed as flight files by fuzz_flight_file.) Each names the RCAM, the smaller
// aircraft file: its YAML is parsed at every input, and the CSV is what is fuzzed here.
#include <array>

#include "config_file_fuzzer.hpp"
#include "fdi/config/flight_file.hpp"

namespace {

constexpr std::array<const char*, 3> kFlights = {
    "aircraft: ../../../scenarios/aircraft/rcam.yaml\n"
    "source: {kind: truth_csv, file: recorded.csv}\n",
    "aircraft: ../../../scenarios/aircraft/rcam.yaml\n"
    "air: {delta_isa_K: 5, baro_correction_m: 20}\n"
    "source:\n"
    "  kind: truth_csv\n"
    "  file: recorded.csv\n"
    "  time: {column: time, unit: ms}\n"
    "  columns:\n"
    "    h: {column: alt, unit: ft}\n"
    "    V_tas: {column: tas, unit: kt}\n"
    "    alpha: {column: aoa, unit: deg}\n"
    "    theta: {unit: deg}\n"
    "    fz_cg: {unit: g}\n",
    "aircraft: ../../../scenarios/aircraft/rcam.yaml\n"
    "source:\n"
    "  kind: measurements_csv\n"
    "  file: recorded.csv\n"
    "  columns:\n"
    "    alpha_1: {fresh: on_change, gaps: true}\n"
    "    alpha_2: {rate_hz: 16, unit: deg}\n"
    "    pt_1: {column: pt, unit: hPa, gaps: true}\n",
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  fdi::SourceFiles& files = fdi::fuzz::repository_files();
  files[fdi::fuzz::fuzzed_path("recorded.csv")].assign(reinterpret_cast<const char*>(data + 1), size - 1);
  const char* flight = kFlights[data[0] % kFlights.size()];
  return fdi::fuzz::fuzz_config_file(reinterpret_cast<const std::uint8_t*>(flight), std::char_traits<char>::length(flight),
                                     "recorded.yaml", [](const std::string& path) { fdi::load_flight_file(path); });
}
