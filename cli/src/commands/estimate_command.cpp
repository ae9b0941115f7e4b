// fdibench estimate: one flight, one fault case, every estimator of an estimator file on the same
// measurement frames (common random numbers), their outputs as CSV, written as the flight runs.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "fdi/config/estimator_file.hpp"
#include "fdi/config/fault_file.hpp"
#include "fdi/config/flight_file.hpp"
#include "fdi/config/sensor_file.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "fdi/recorded/estimate_csv.hpp"
#include "fdi/runner/estimator_bank.hpp"
#include "fdi/runner/estimator_knowledge.hpp"
#include "fdi/runner/flight_frames.hpp"

namespace fdi::cli {
namespace {

struct EstimateOptions {
  std::string flight, sensors, estimators, out;
  std::optional<std::string> faults;
  std::optional<unsigned long long> seed;
  bool air_data_channels = false;
};

// The first flag of each sensor of the three CSV channels, for the summary on stderr.
std::string flag_summary(const std::string& name, const EstimatorOutput& out) {
  std::string s;
  for (int i = 0; i < out.sensor_count; ++i) {
    const SensorStatus& st = out.sensors[i];
    if (std::isnan(st.t_first_fault)) continue;
    s += fmt::format("{}{} at {:.2f} s{}", s.empty() ? "" : ", ", signal_name(st.signal), st.t_first_fault,
                     st.fault ? "" : " (re-admitted)");
  }
  return fmt::format("  {}: {}\n", name, s.empty() ? "no sensor flagged" : "flagged " + s);
}

}  // namespace

Command add_estimate_command(CLI::App& app) {
  auto o = std::make_shared<EstimateOptions>();
  CLI::App* sub = app.add_subcommand(
      "estimate", "Run every estimator of an estimator file on one simulated flight with one fault case, "
                  "and write their estimates, health scores and flags as CSV");
  sub->add_option("flight", o->flight, "Flight file (scenarios/flights/*.yaml)")->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--sensors", o->sensors,
                  "Sensor file: the IRU, the three ADIRUs, GPS and engine sensors, their rates and errors "
                  "(scenarios/sensors/default.yaml)")
      ->required()->check(CLI::ExistingFile);
  sub->add_option("--faults", o->faults,
                  "Fault file: one fault case, the faults injected on the measurements "
                  "(scenarios/faults/*.yaml); left out: a fault-free run")
      ->check(CLI::ExistingFile);
  sub->add_option("--estimators", o->estimators,
                  "Estimator file: the estimators and their tuning (scenarios/estimators/default.yaml)")
      ->required()->check(CLI::ExistingFile);
  sub->add_option("--out", o->out, "Output CSV, one row per frame (columns below)")->required();
  sub->add_option("--seed", o->seed,
                  fmt::format("Seed of the run: every sensor error and random fault draw (default {}); the "
                              "turbulence keeps the flight file's seed", kDefaultSeed));
  sub->add_flag("--air-data-channels", o->air_data_channels,
                "Also the columns of cas, mach, ps, pt and tt (Alcalay et al.'s air-data AEKF: its CAS and Mach, "
                "its pressure and temperature probes)");
  sub->footer(
      "The flight is simulated once; its truth goes through the sensor suite, where the faults act\n"
      "on the measurements, and every estimator sees the same frames in time order (never the\n"
      "truth). The first frame initialises the estimators; there is one row per later frame:\n"
      "  t, then for each estimator NAME (its 'name:' in the estimator file) and channel C in\n"
      "  V_tas, alpha, beta: NAME.C_hat (consolidated value, m/s or rad), NAME.score_C_1..3 (health\n"
      "  score of sensor 1..3: S for kinematic_aekf and wind_kinematic_aekf, windowed NIS for\n"
      "  ekf_chi2, |x - median| / threshold for triplex_voter; nan when not scored at that frame or,\n"
      "  for wind_kinematic_aekf, while every sensor of the channel disagrees with its model),\n"
      "  NAME.flag_C_1..3 (0/1).\n"
      "The CSV is written as the flight runs. A faulty run and its fault-free twin with the same\n"
      "--seed differ by the fault only. docs/estimators.md documents the estimator files.\n"
      "Examples:\n"
      "  fdibench estimate scenarios/flights/cruise.yaml --sensors scenarios/sensors/default.yaml \\\n"
      "      --faults scenarios/faults/van-eykeren-chu-case-3.yaml \\\n"
      "      --estimators scenarios/estimators/default.yaml --out out/case-3.csv\n"
      "  fdibench estimate scenarios/flights/pitch-up.yaml --sensors scenarios/sensors/default.yaml \\\n"
      "      --estimators scenarios/estimators/default.yaml --out out/pitch-up-fault-free.csv --seed 7");
  return [o]() -> int {
    // Every file is read and checked before anything runs.
    const FlightSpec spec = load_flight_file(o->flight);
    const SensorSuiteSpec sensors = load_sensor_file(o->sensors);
    FaultCase faults;
    faults.name = "fault-free";
    if (o->faults) faults = load_fault_file(*o->faults);
    const std::vector<EstimatorSpec> specs = load_estimator_file(o->estimators);
    std::string why;
    if (!sensors.rates_fit(spec.rate_hz, &why)) {
      std::cerr << fmt::format("error: {} cannot be sampled by the frames of {} ({:g} Hz): {}\n", o->sensors,
                               o->flight, spec.rate_hz, why);
      return kExitUsage;
    }
    for (const FaultSpec& f : faults.faults)
      if (f.onset_s >= spec.duration_s)
        std::cerr << fmt::format("note: a fault of {} starts at {:g} s, after the end of the flight ({:g} s)\n",
                                 faults.name, f.onset_s, spec.duration_s);
    const std::uint64_t seed = o->seed.value_or(kDefaultSeed);

    const SensorGeometry geometry = sensor_geometry(spec.aircraft);
    // What run tells the estimators of an undispersed run: the flight is its own nominal.
    const RunInputs inputs{spec, sensors, {faults}};
    const EstimatorKnowledge known = estimator_knowledge(inputs, inputs);
    std::vector<std::string> names;
    for (const EstimatorSpec& s : specs) names.push_back(s.name);
    EstimatorBank estimators;
    try {
      estimators = EstimatorBank(specs, known.context());
    } catch (const std::invalid_argument& e) {
      std::cerr << fmt::format("error: {}: {}\n", o->estimators, e.what());
      return kExitUsage;
    }
    PreparedFlight flight = prepare_flight(spec);

    const std::filesystem::path out_path(o->out);
    if (out_path.has_parent_path()) std::filesystem::create_directories(out_path.parent_path());
    std::ofstream out(o->out);
    if (!out) {
      std::cerr << "error: cannot write " << o->out << '\n';
      return kExitFailure;
    }
    EstimateCsvWriter writer(out, names, {}, o->air_data_channels);
    long rows = 0;
    const auto t0 = std::chrono::steady_clock::now();
    // The frames of the flight whatever its source: the sensor suite on its truth (simulated or
    // recorded), or its recorded measurements with the faults on top.
    const auto err = run_frames(flight, sensors, geometry, seed, faults, [&](const MeasurementFrame& frame) {
      if (!estimators.feed(frame)) return true;  // the first frame initialises them
      writer.write(frame.t, estimators.outputs());
      ++rows;
      return out.good();  // a full disk stops the flight instead of truncating silently
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.flush();
    if (!out.good()) {
      std::cerr << fmt::format("error: writing {} failed after {} rows\n", o->out, rows);
      return kExitFailure;
    }
    if (err) {
      std::cerr << fmt::format("error: simulation of {} failed at t = {:.4f} s: {} ({} rows written to {})\n",
                               o->flight, err->t, err->reason, rows, o->out);
      return kExitFailure;
    }
    std::string summary = fmt::format(
        "estimated {:.1f} s of {} with fault case '{}' (seed {}), {} estimators, in {:.3f} s wall: {} rows -> {}\n",
        spec.duration_s, o->flight, faults.name, seed, estimators.size(), wall, rows, o->out);
    for (std::size_t k = 0; k < estimators.size(); ++k)
      if (const EstimatorOutput* out_k = estimators.outputs()[k]) summary += flag_summary(names[k], *out_k);
    std::cerr << summary;
    return kExitOk;
  };
}

}  // namespace fdi::cli
