// Cost of one Estimator::step for the kinematic filters of Van Eykeren & Chu (kinematic_aekf in both fusion
// modes, ekf_chi2, and the wind-aware wind_kinematic_aekf), one thread, on a recorded frame stream: the cruise flight
// (scenarios/flights/cruise.yaml, 60 s at 100 Hz) through the default sensor suite, recorded once
// outside the timed loop (recorded_frames.hpp, shared with the voter's benchmark). Two streams:
//   recorded:  the suite's own rates (IRU 50 Hz, AoA and sideslip 16 Hz, V_TAS 8 Hz): the mean
//              cost per 100 Hz frame;
//   all_fresh: every air-data and attitude value flagged fresh at every frame: 11 measurements
//              per step, the worst case (budget: <= 2 us for kinematic_aekf).
// Times are process CPU time per step (bench/README.md); the stream restarts (reset) at its end.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "fdi/estimators/airdata_aekf.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/estimators/wind_kinematic_aekf.hpp"
#include "recorded_frames.hpp"

namespace {

const fdi::SensorErrorBudget& budget() { return fdi::bench::cruise_recording().budget; }

// The recording with every air-data and attitude value flagged fresh at every frame.
const std::vector<fdi::MeasurementFrame>& all_fresh() {
  static const std::vector<fdi::MeasurementFrame> frames = [] {
    std::vector<fdi::MeasurementFrame> f = fdi::bench::cruise_recording().frames;
    for (fdi::MeasurementFrame& fr : f)
      for (fdi::Channel c : {fdi::Channel::vtas, fdi::Channel::alpha, fdi::Channel::beta, fdi::Channel::phi,
                             fdi::Channel::theta})
        for (int i = 0; i < fdi::sensor_count(c); ++i) fr.flags[fdi::signal_index(c, i)] |= fdi::kFresh;
    return f;
  }();
  return frames;
}

void run(benchmark::State& state, fdi::Estimator& est, const std::vector<fdi::MeasurementFrame>& frames) {
  std::size_t k = 1;
  est.reset(frames[0]);
  for (auto _ : state) {
    if (k == frames.size()) {
      est.reset(frames[0]);
      k = 1;
    }
    benchmark::DoNotOptimize(est.step(frames[k++]).estimates[1].value);
  }
  state.counters["frames"] = static_cast<double>(frames.size());
}

const std::vector<fdi::MeasurementFrame>& stream(bool fresh) {
  return fresh ? all_fresh() : fdi::bench::cruise_recording().frames;
}

void BM_kinematic_aekf(benchmark::State& state, fdi::FusionMode mode, bool all_fresh) {
  fdi::KinematicAekfParams p;
  p.fusion = mode;
  fdi::KinematicAekf est(p, budget());
  run(state, est, stream(all_fresh));
}

void BM_ekf_chi2(benchmark::State& state, bool all_fresh) {
  fdi::EkfChi2 est(fdi::EkfChi2Params{}, budget());
  run(state, est, stream(all_fresh));
}

// Alcalay et al.'s air-data AEKF on the same stream (its alpha, Ps, Pt, Tt, sideslip, n_z and engine
// samples at the suite's rates), built on the cruise's nominal aircraft (budget: <= 3 us);
// all_fresh: every probe, sideslip vane and IRU value fresh at every frame (14 scalar updates).
const std::vector<fdi::MeasurementFrame>& airdata_all_fresh() {
  static const std::vector<fdi::MeasurementFrame> frames = [] {
    std::vector<fdi::MeasurementFrame> f = fdi::bench::cruise_recording().frames;
    for (fdi::MeasurementFrame& fr : f)
      for (fdi::Channel c : {fdi::Channel::alpha, fdi::Channel::beta, fdi::Channel::ps, fdi::Channel::pt,
                             fdi::Channel::tt, fdi::Channel::fx, fdi::Channel::fy, fdi::Channel::fz})
        for (int i = 0; i < fdi::sensor_count(c); ++i) fr.flags[fdi::signal_index(c, i)] |= fdi::kFresh;
    return f;
  }();
  return frames;
}

void BM_airdata_aekf(benchmark::State& state, bool all_fresh) {
  static const fdi::AircraftParams aircraft = fdi::load_flight_file(FDI_CRUISE_FLIGHT).aircraft;
  fdi::AirdataAekf est(fdi::AirdataAekfParams{}, budget(), aircraft);
  run(state, est, all_fresh ? airdata_all_fresh() : stream(false));
}

// The wind-aware kinematic AEKF (10 states; the 11 slots, the heading, the GPS velocity and the lift
// reference), with and without the lift reference (budget: <= 3 us); all_fresh as kinematic_aekf's,
// plus the GPS velocity and heading fresh at every frame.
const std::vector<fdi::MeasurementFrame>& wind_all_fresh() {
  static const std::vector<fdi::MeasurementFrame> frames = [] {
    std::vector<fdi::MeasurementFrame> f = all_fresh();
    for (fdi::MeasurementFrame& fr : f)
      for (fdi::Channel c : {fdi::Channel::psi, fdi::Channel::gps_vn, fdi::Channel::gps_ve, fdi::Channel::gps_vd,
                             fdi::Channel::fz})
        fr.flags[fdi::signal_index(c)] |= fdi::kFresh;
    return f;
  }();
  return frames;
}

void BM_wind_kinematic_aekf(benchmark::State& state, bool lift, bool all_fresh) {
  static const fdi::AircraftParams aircraft = fdi::load_flight_file(FDI_CRUISE_FLIGHT).aircraft;
  fdi::WindKinematicAekfParams p;
  p.lift.enabled = lift;
  fdi::WindKinematicAekf est(p, budget(), aircraft);
  run(state, est, all_fresh ? wind_all_fresh() : stream(false));
}

benchmark::internal::Benchmark* configure(benchmark::internal::Benchmark* b) {
  return b->MeasureProcessCPUTime()->Unit(benchmark::kNanosecond)->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

const bool registered = [] {
  using fdi::FusionMode;
  for (bool fresh : {false, true}) {
    const std::string s = fresh ? "all_fresh" : "recorded";
    configure(benchmark::RegisterBenchmark(("estimator/kinematic_aekf/fused/" + s).c_str(),
                                           [=](benchmark::State& st) { BM_kinematic_aekf(st, FusionMode::fused_measurement, fresh); }));
    configure(benchmark::RegisterBenchmark(("estimator/kinematic_aekf/separate/" + s).c_str(),
                                           [=](benchmark::State& st) { BM_kinematic_aekf(st, FusionMode::separate_measurements, fresh); }));
    configure(benchmark::RegisterBenchmark(("estimator/ekf_chi2/" + s).c_str(),
                                           [=](benchmark::State& st) { BM_ekf_chi2(st, fresh); }));
    configure(benchmark::RegisterBenchmark(("estimator/wind_kinematic_aekf/lift/" + s).c_str(),
                                           [=](benchmark::State& st) { BM_wind_kinematic_aekf(st, true, fresh); }));
    configure(benchmark::RegisterBenchmark(("estimator/wind_kinematic_aekf/wind_only/" + s).c_str(),
                                           [=](benchmark::State& st) { BM_wind_kinematic_aekf(st, false, fresh); }));
  }
  configure(benchmark::RegisterBenchmark("estimator/airdata_aekf/recorded",
                                         [](benchmark::State& st) { BM_airdata_aekf(st, false); }));
  configure(benchmark::RegisterBenchmark("estimator/airdata_aekf/all_fresh",
                                         [](benchmark::State& st) { BM_airdata_aekf(st, true); }));
  return true;
}();

}  // namespace
