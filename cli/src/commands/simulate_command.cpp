// fdibench simulate: one flight file to its truth time history and, through a sensor suite with
// an optional fault case, to its measurement frames.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "fdi/config/fault_file.hpp"
#include "fdi/config/flight_file.hpp"
#include "fdi/config/sensor_file.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "fdi/recorded/frames_csv.hpp"
#include "fdi/recorded/truth_csv.hpp"
#include "fdi/runner/flight_frames.hpp"
#include "fdi/runner/flight_truth.hpp"

namespace fdi::cli {
namespace {

struct SimulateOptions {
  std::string flight;
  std::optional<std::string> out, frames, sensors, faults;
  std::optional<unsigned long long> seed;
};

// An output file, its folder created; nullopt (and a message) when it cannot be written.
std::unique_ptr<std::ofstream> open_output(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  auto out = std::make_unique<std::ofstream>(path);
  if (!*out) {
    std::cerr << "error: cannot write " << path << '\n';
    return nullptr;
  }
  return out;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Simulate a flight file and write the truth time history and/or the measurement frames as CSV");
  sub->add_option("flight", o->flight, "Flight file (scenarios/flights/*.yaml)")->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", o->out, "Truth CSV (columns: see README, 'Truth CSV')");
  sub->add_option("--frames", o->frames,
                  "Measurement-frame CSV: what the sensors deliver at each base-rate tick (columns below)");
  CLI::Option* sensors = sub->add_option(
      "--sensors", o->sensors,
      "Sensor file for --frames (scenarios/sensors/*.yaml); left out: the built-in civil-transport "
      "suite, scenarios/sensors/default.yaml")->check(CLI::ExistingFile);
  CLI::Option* faults = sub->add_option(
      "--faults", o->faults, "Fault file for --frames: one fault case on the measurements (scenarios/faults/*.yaml)")
      ->check(CLI::ExistingFile);
  sub->add_option("--seed", o->seed,
                  fmt::format("Seed of the run: the flight's turbulence (replaces air.turbulence.seed) and, "
                              "through derive_seed, every sensor error and random fault draw (default {}; "
                              "the turbulence then keeps the flight file's seed)",
                              kDefaultSeed));
  sub->footer(
      "A flight file names the aircraft file, the initial condition (trimmed: altitude_m or\n"
      "altitude_ft; tas_mps, tas_kt or mach; gamma_deg; heading_deg; trim: level | turn with\n"
      "turn_rate_dps), air (wind_ned_mps, wind_shear_ned_per_m, wind_table, delta_isa_K,\n"
      "baro_correction_m or atmosphere_table: [{altitude_m, delta_isa_K, baro_correction_m}],\n"
      "turbulence: {intensity: light|moderate|severe, seed}), earth (model:\n"
      "flat | rotating, latitude_deg, longitude_deg), autopilot (altitude_hold, speed_hold,\n"
      "heading_hold, gains), manoeuvres (pitch_up, sideslip, turn, bank_to_bank, climb),\n"
      "configuration (the flap lever: {initial: NAME, changes: [{at_s | cas_above_kt |\n"
      "cas_below_kt, setting: NAME}]}, NAME one of the aircraft's configurations, b747: clean,\n"
      "flaps_20, landing; left out: the first throughout), duration_s, rate_hz,\n"
      "integrator (method: cvode_adams | cvode_bdf | arkode_erk | rk4, rtol) and controls: a list of\n"
      "{channel: elevator|aileron|rudder|throttle, shape: step|pulse|doublet|ramp, start_s,\n"
      "width_s, amplitude_deg (surfaces) or amplitude (throttle units)} added to the trim.\n"
      "See scenarios/flights/approach.yaml. Give --out, --frames or both.\n"
      "Frames (--frames): t, then alpha_1..3, beta_1..3, ps_1..3, pt_1..3, tt_1..3, vtas_1..3,\n"
      "cas_1..3, mach_1..3, fx_iru, fy_iru, fz_iru, p_m, q_m, r_m, phi_m, theta_m, psi_m, gps_vn,\n"
      "gps_ve, gps_vd, gps_h, eng_ps, eng_mach, eng_tt (SI, rad; nan for a lost sample), then\n"
      "valid_<signal> (0/1) and fresh_<signal> (1: a new sample at this tick, 0: held) for the same\n"
      "40 signals, then configuration (the flaps' position). Sensor streams come from derive_seed(seed, \"sensors\"), fault streams from\n"
      "derive_seed(seed, \"faults\"): a faulty run and its fault-free twin with the same --seed differ\n"
      "by the fault only (docs/sensors.md). The CSVs are written as the flight runs: after a failure\n"
      "(exit 1) the rows before it are kept.");
  sensors->needs(sub->get_option("--frames"));
  faults->needs(sub->get_option("--frames"));
  return [o]() -> int {
    if (!o->out && !o->frames) {
      std::cerr << "error: nothing to write: give --out (truth CSV), --frames (measurement frames) or both\n";
      return kExitUsage;
    }
    // Every file is read and checked before anything runs.
    FlightSpec spec = load_flight_file(o->flight);
    if (o->seed && spec.turbulence)
      spec.turbulence->seed = *o->seed;
    else if (o->seed && !o->frames)
      std::cerr << "note: this flight has no random element (no turbulence); --seed has no "
                   "effect on it\n";
    // Recorded measurements (source: measurements_csv) have no truth: only their frames, with the
    // faults added on top (run_frames).
    const bool recorded_frames = has_recorded_measurements(spec);
    if (recorded_frames && o->out) {
      std::cerr << fmt::format("error: {} has recorded measurements and no truth: give --frames, not --out\n",
                               o->flight);
      return kExitUsage;
    }
    std::optional<SensorSuite> suite;
    SensorSuiteSpec sensors;
    FaultCase fault_case;
    fault_case.name = "fault-free";
    const std::uint64_t run_seed = o->seed.value_or(kDefaultSeed);
    if (o->frames) {
      if (o->sensors) sensors = load_sensor_file(*o->sensors);
      if (o->faults) fault_case = load_fault_file(*o->faults);
      std::string why;
      if (!recorded_frames && !sensors.rates_fit(spec.rate_hz, &why)) {
        std::cerr << fmt::format("error: {} cannot be sampled by the frames of {} ({:g} Hz): {}\n",
                                 o->sensors.value_or("the default sensor suite"), o->flight, spec.rate_hz, why);
        return kExitUsage;
      }
      for (const FaultSpec& f : fault_case.faults)
        if (f.onset_s >= spec.duration_s)
          std::cerr << fmt::format("note: a fault of {} starts at {:g} s, after the end of the flight ({:g} s)\n",
                                   fault_case.name, f.onset_s, spec.duration_s);
      // The run's own aircraft: the sensors sit at their positions from its CG.
      if (!recorded_frames) suite.emplace(sensors, sensor_geometry(spec.aircraft), spec.rate_hz, run_seed, fault_case);
    }
    PreparedFlight flight = prepare_flight(spec);

    std::unique_ptr<std::ofstream> truth_out, frames_out;
    if (o->out && !(truth_out = open_output(*o->out))) return kExitFailure;
    if (o->frames && !(frames_out = open_output(*o->frames))) return kExitFailure;
    std::optional<TruthCsvWriter> truth_writer;
    std::optional<FramesCsvWriter> frames_writer;
    if (truth_out) truth_writer.emplace(*truth_out, static_cast<int>(spec.aircraft.engines.size()));
    if (frames_out) frames_writer.emplace(*frames_out);
    auto good = [&] { return (!truth_out || truth_out->good()) && (!frames_out || frames_out->good()); };

    SimulationStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    // A full disk stops the flight instead of truncating silently.
    const auto err =
        recorded_frames
            ? run_frames(flight, sensors, sensor_geometry(spec.aircraft), run_seed, fault_case,
                         [&](const MeasurementFrame& f) {
                           frames_writer->write(f);
                           return good();
                         },
                         &stats)
            : run_flight(flight,
                         [&](const TruthSample& s) {
                           if (truth_writer) truth_writer->write(s);
                           if (frames_writer) frames_writer->write(suite->step(s));
                           return good();
                         },
                         &stats);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (truth_out) truth_out->flush();
    if (frames_out) frames_out->flush();
    const std::string written = fmt::format("{}{}{}", o->out.value_or(""), o->out && o->frames ? " and " : "",
                                            o->frames.value_or(""));
    if (!good()) {
      std::cerr << fmt::format("error: writing {} failed after {} samples\n", written, stats.samples);
      return kExitFailure;
    }
    if (err) {
      std::cerr << fmt::format("error: simulation of {} failed at t = {:.4f} s: {} ({} samples written to {})\n",
                               o->flight, err->t, err->reason, stats.samples, written);
      return kExitFailure;
    }
    std::cerr << fmt::format(
        "simulated {:.1f} s of {} in {:.3f} s wall ({:.0f}x real time, with CSV output): {} samples "
        "at {:g} Hz -> {}; {} right-hand-side evaluations, {} steps, {} restarts ({})\n",
        spec.duration_s, spec.aircraft.name, wall, spec.duration_s / std::max(wall, 1e-9),
        stats.samples, spec.rate_hz, written, stats.integrator.rhs_evals, stats.integrator.steps,
        stats.integrator.restarts, to_string(spec.integrator.method));
    if (o->frames)
      std::cerr << fmt::format("frames: sensors {}, fault case '{}', run seed {}\n",
                               o->sensors.value_or("built-in civil-transport suite"), fault_case.name, run_seed);
    return kExitOk;
  };
}

}  // namespace fdi::cli
