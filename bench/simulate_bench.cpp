// Simulator throughput on the approach flight (scenarios/flights/approach.yaml) and on the
// cruise flight (scenarios/flights/cruise.yaml) in moderate turbulence: one thread, 100 Hz truth
// kept in memory (the Trajectory overload of fdi::simulate). One benchmark per integrator option
// and restart policy, the cruise's band and tolerance trade-off, plus the cost of one
// right-hand-side evaluation and of one turbulence sample.
//
// Times are process CPU time (MeasureProcessCPUTime, without UseRealTime), so the kIsRate counter
// realtime_factor is simulated seconds per CPU second. See bench/README.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fdi/config/flight_file.hpp"
#include "fdi/models/dryden_turbulence.hpp"
#include "fdi/models/rigid_body.hpp"
#include "fdi/models/simulation.hpp"

#ifndef FDI_APPROACH_FLIGHT
#error "FDI_APPROACH_FLIGHT (path of scenarios/flights/approach.yaml) must be defined"
#endif
#ifndef FDI_CRUISE_FLIGHT
#error "FDI_CRUISE_FLIGHT (path of scenarios/flights/cruise.yaml) must be defined"
#endif

namespace {

// The approach flight, loaded and trimmed once, outside every timed loop.
struct LoadedFlight {
  std::optional<fdi::PreparedFlight> flight;
  std::string error;
};

const LoadedFlight& approach() {
  static const LoadedFlight loaded = [] {
    LoadedFlight l;
    try {
      l.flight = fdi::prepare_flight(fdi::load_flight_file(FDI_APPROACH_FLIGHT));
    } catch (const std::exception& e) {
      l.error = std::string("cannot prepare " FDI_APPROACH_FLIGHT ": ") + e.what();
    }
    return l;
  }();
  return loaded;
}

enum class Restarts {
  breakpoints,  // restart at every input jump or kink (the flight file's default)
  none,         // stop at the breakpoints but keep the solver's history across them
  every_10ms,   // breakpoints plus every 0.01 s: what a 100 Hz discrete-time law forces
};

struct Method {
  const char* name;
  fdi::IntegratorMethod method;
  double rk4_step_s;  // rk4 only
};

fdi::IntegratorOptions options_for(fdi::IntegratorOptions o, const Method& m, Restarts r) {
  // Everything else (rtol, atol_scale, max_step_s) stays as the flight file sets it.
  o.method = m.method;
  o.rk4_step_s = m.rk4_step_s;
  o.restart_at_breakpoints = r != Restarts::none;
  o.restart_interval_s = r == Restarts::every_10ms ? 0.01 : 0.0;
  return o;
}

long expected_samples(const fdi::SimulationSetup& s) {
  return static_cast<long>(std::floor(s.duration_s * s.rate_hz + 1e-9)) + 1;
}

// Reference for the accuracy counters: RK4 at 1 ms, restarting at the breakpoints.
const fdi::Trajectory& reference() {
  static const fdi::Trajectory ref = [] {
    fdi::SimulationSetup s = approach().flight->setup;
    s.integrator = options_for(s.integrator, {"rk4_1ms", fdi::IntegratorMethod::rk4, 1e-3},
                               Restarts::breakpoints);
    return fdi::simulate(s);
  }();
  return ref;
}

// Accuracy against an RK4 1 ms reference run: max over all samples of |d alpha| and |d TAS|.
void set_accuracy_counters(benchmark::State& state, const fdi::Trajectory& tr, const fdi::Trajectory& ref) {
  if (ref.error || ref.samples.size() != tr.samples.size()) {
    state.SkipWithError("the RK4 1 ms reference run failed");
    return;
  }
  double da = 0.0, dv = 0.0;
  for (size_t i = 0; i < tr.samples.size(); ++i) {
    da = std::max(da, std::abs(tr.samples[i].alpha - ref.samples[i].alpha));
    dv = std::max(dv, std::abs(tr.samples[i].tas_mps - ref.samples[i].tas_mps));
  }
  state.counters["max_dalpha_rad"] = benchmark::Counter(da);
  state.counters["max_dV_mps"] = benchmark::Counter(dv);
}

void BM_approach(benchmark::State& state, Method method, Restarts restarts) {
  const LoadedFlight& loaded = approach();
  if (!loaded.flight) {
    state.SkipWithError(loaded.error.c_str());
    return;
  }
  fdi::SimulationSetup setup = loaded.flight->setup;
  setup.integrator = options_for(setup.integrator, method, restarts);
  const long n_expected = expected_samples(setup);

  fdi::Trajectory tr;
  for (auto _ : state) {
    tr = fdi::simulate(setup);
    benchmark::DoNotOptimize(tr.samples.data());
    benchmark::ClobberMemory();
    if (tr.error) {
      const std::string msg =
          "simulation failed at t = " + std::to_string(tr.error->t) + " s: " + tr.error->reason;
      state.SkipWithError(msg.c_str());
      return;
    }
    if (static_cast<long>(tr.samples.size()) != n_expected || tr.stats.samples != n_expected) {
      const std::string msg = "expected " + std::to_string(n_expected) + " samples, got " +
                              std::to_string(tr.samples.size());
      state.SkipWithError(msg.c_str());
      return;
    }
  }

  // Outside the timed loop; every run is deterministic, so the last one stands for all.
  const double duration = setup.duration_s;
  const fdi::IntegratorStats& st = tr.stats.integrator;
  using benchmark::Counter;
  // kIsRate divides by the measured time, here process CPU time: simulated s per CPU s.
  state.counters["realtime_factor"] =
      Counter(duration * static_cast<double>(state.iterations()), Counter::kIsRate);
  state.counters["rhs_per_sim_s"] = Counter(static_cast<double>(st.rhs_evals) / duration);
  state.counters["steps"] = Counter(static_cast<double>(st.steps));
  state.counters["restarts"] = Counter(static_cast<double>(st.restarts));

  // Accuracy against the RK4 1 ms reference: max over all samples of |d alpha| and |d TAS|.
  const fdi::Trajectory& ref = reference();
  set_accuracy_counters(state, tr, ref);
}

// Times `eval(ydot, out)`, one right-hand-side evaluation (out: a TruthSample to fill with
// `truth`, else null), and reports evaluations per CPU second; a failed evaluation is an error.
template <class Eval>
void time_rhs(benchmark::State& state, std::size_t size, bool truth, Eval eval) {
  std::vector<double> ydot(size);
  fdi::TruthSample sample;
  fdi::TruthSample* out = truth ? &sample : nullptr;
  fdi::RhsStatus status = fdi::RhsStatus::ok;
  for (auto _ : state) {
    status = eval(ydot, out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(ydot.data());
    benchmark::DoNotOptimize(sample);
    benchmark::ClobberMemory();
  }
  if (status != fdi::RhsStatus::ok)
    state.SkipWithError((std::string("rhs failed: ") + fdi::to_string(status)).c_str());
  state.counters["evals_per_cpu_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// One evaluation of the aircraft's 6-DOF right-hand side at the trimmed state under the trim
// commands; with `truth`, the call also fills a TruthSample (simulate() does that once per sample).
void BM_rigid_body_rhs(benchmark::State& state, bool truth) {
  const LoadedFlight& loaded = approach();
  if (!loaded.flight) {
    state.SkipWithError(loaded.error.c_str());
    return;
  }
  const fdi::PreparedFlight& f = *loaded.flight;
  const std::vector<double>& y = f.trim.state;
  const double t = 0.0;
  time_rhs(state, y.size(), truth, [&](std::vector<double>& ydot, fdi::TruthSample* out) {
    benchmark::DoNotOptimize(t);
    return fdi::rigid_body_derivative(*f.aircraft, f.setup.environment, t, y, f.trim.commands, ydot, out);
  });
}

// What the integrators actually call: the whole flight's right-hand side (the aircraft and the
// open-loop command source) at the initial state.
void BM_flight_rhs(benchmark::State& state) {
  const LoadedFlight& loaded = approach();
  if (!loaded.flight) {
    state.SkipWithError(loaded.error.c_str());
    return;
  }
  const fdi::SimulationSetup& s = loaded.flight->setup;
  const fdi::FlightModel model = fdi::make_flight_model(s);
  const std::vector<double>& y = s.initial_state;
  const double t = 1.0;
  time_rhs(state, y.size(), false, [&](std::vector<double>& ydot, fdi::TruthSample* out) {
    benchmark::DoNotOptimize(t);
    return fdi::flight_derivative(model, t, t, y, ydot, out);
  });
}

// The whole-envelope target: scenarios/flights/cruise.yaml (B747, Mach 0.8, 35 000 ft, autopilot)
// in moderate instead of light turbulence, one thread, 100 Hz truth kept in memory. Variants:
// the band's upper edge (DrydenSpec::max_frequency_hz; 0 keeps the flight file's default), the
// relative tolerance (0 keeps the flight file's), and the same flight in calm air (the floor the
// turbulence adds to). The field is built by prepare_flight, outside the timed loop (the counter
// prepare_ms: load_flight_file excluded, trim and field included; the calm flight's is the trim).
struct CruiseCase {
  bool turbulence = true;
  double max_frequency_hz = 0.0;
  double rtol = 0.0;
};

struct PreparedCruise {
  std::optional<fdi::PreparedFlight> flight;
  double duration_s = 0.0;
  double prepare_ms = 0.0;
  std::string error;
};

PreparedCruise prepare_cruise(const CruiseCase& c) {
  PreparedCruise out;
  try {
    fdi::FlightSpec spec = fdi::load_flight_file(FDI_CRUISE_FLIGHT);
    if (!spec.turbulence) {
      out.error = "cruise.yaml has no turbulence block";
      return out;
    }
    if (c.turbulence) {
      spec.turbulence->intensity = fdi::TurbulenceIntensity::moderate;
      if (c.max_frequency_hz > 0.0) spec.turbulence->max_frequency_hz = c.max_frequency_hz;
    } else {
      spec.turbulence.reset();
    }
    if (c.rtol > 0.0) spec.integrator.rtol = c.rtol;
    const auto t0 = std::chrono::steady_clock::now();
    out.flight = fdi::prepare_flight(spec);
    const auto t1 = std::chrono::steady_clock::now();
    out.prepare_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    out.duration_s = spec.duration_s;
  } catch (const std::exception& e) {
    out.error = std::string("cannot prepare " FDI_CRUISE_FLIGHT ": ") + e.what();
  }
  return out;
}

// Reference for the accuracy counters: RK4 at 1 ms in the same field (the default band's top
// frequency, 2 Hz, is resolved with omega h = 0.013).
const fdi::Trajectory& cruise_reference(const CruiseCase& c) {
  static std::map<std::pair<double, bool>, fdi::Trajectory> cache;
  const auto key = std::make_pair(c.max_frequency_hz, c.turbulence);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  PreparedCruise p = prepare_cruise({c.turbulence, c.max_frequency_hz, 0.0});
  fdi::Trajectory ref;
  if (p.flight) {
    fdi::SimulationSetup s = p.flight->setup;
    s.integrator.method = fdi::IntegratorMethod::rk4;
    s.integrator.rk4_step_s = 1e-3;
    ref = fdi::simulate(s);
  }
  return cache.emplace(key, std::move(ref)).first->second;
}

void BM_cruise(benchmark::State& state, CruiseCase c) {
  const PreparedCruise p = prepare_cruise(c);
  if (!p.flight) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  const fdi::SimulationSetup& setup = p.flight->setup;
  const long n_expected = expected_samples(setup);
  fdi::IntegratorStats st;
  fdi::Trajectory tr;
  for (auto _ : state) {
    tr = fdi::simulate(setup);
    benchmark::DoNotOptimize(tr.samples.data());
    benchmark::ClobberMemory();
    if (tr.error) {
      state.SkipWithError(tr.error->reason.c_str());
      return;
    }
    if (static_cast<long>(tr.samples.size()) != n_expected) {
      state.SkipWithError("wrong number of samples");
      return;
    }
    st = tr.stats.integrator;
  }
  using benchmark::Counter;
  state.counters["realtime_factor"] =
      Counter(p.duration_s * static_cast<double>(state.iterations()), Counter::kIsRate);
  state.counters["rhs_per_sim_s"] = Counter(static_cast<double>(st.rhs_evals) / p.duration_s);
  state.counters["steps"] = Counter(static_cast<double>(st.steps));
  state.counters["prepare_ms"] = Counter(p.prepare_ms);
  if (const auto& turb = setup.environment.turbulence) {
    state.counters["band_edge_OL"] = Counter(turb->band_edge());
    state.counters["table_kB"] = Counter(static_cast<double>(turb->table_bytes()) / 1024.0);
  }
  const fdi::Trajectory& ref = cruise_reference(c);
  set_accuracy_counters(state, tr, ref);
}

// What the integrators call on the cruise flight in moderate turbulence: the B747 with the
// autopilot (a control law that reads the truth, so every evaluation fills it) and the tabulated
// field, at the initial state; with `truth`, as simulate() calls it once per output sample.
void BM_cruise_rhs(benchmark::State& state, bool truth) {
  const PreparedCruise p = prepare_cruise({});
  if (!p.flight) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  const fdi::SimulationSetup& s = p.flight->setup;
  const fdi::FlightModel model = fdi::make_flight_model(s);
  const std::vector<double>& y = s.initial_state;
  const double t = 1.0;
  time_rhs(state, y.size(), truth, [&](std::vector<double>& ydot, fdi::TruthSample* out) {
    benchmark::DoNotOptimize(t);
    return fdi::flight_derivative(model, t, t, y, ydot, out);
  });
}

// One evaluation of the cruise flight's turbulence field (moderate, 35 000 ft), from its tables
// or (direct) from the sums of sinusoids, at points spread over the first 50 xi.
void BM_turbulence_sample(benchmark::State& state, bool direct) {
  const PreparedCruise p = prepare_cruise({});
  if (!p.flight) {
    state.SkipWithError(p.error.c_str());
    return;
  }
  const fdi::DrydenField& f = *p.flight->setup.environment.turbulence;
  const double h = 35000 * 0.3048;
  double x = 0.0;
  fdi::Vec3 acc = fdi::Vec3::Zero();
  for (auto _ : state) {
    x = x < 50.0 ? x + 0.0137 : 0.0;
    const fdi::Vec3 xi(x, 0.9 * x, 1.1 * x);
    const fdi::DrydenField::Sample s = direct ? f.sample_direct(xi, h) : f.sample(xi, h);
    acc += s.gust_G_mps + s.rates_gust_radps;
    benchmark::DoNotOptimize(acc);
  }
  state.counters["evals_per_cpu_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The fastest repetition next to Google Benchmark's mean / median / stddev / cv: on a shared
// machine interference only ever adds time, so the minimum is the steadiest estimate. (Applied to
// the kIsRate counter it gives the slowest repetition's rate; use 120 s / min CPU time instead.)
benchmark::internal::Benchmark* configure(benchmark::internal::Benchmark* b, benchmark::TimeUnit unit) {
  return b->MeasureProcessCPUTime()->Unit(unit)->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

void register_all() {
  const Method methods[] = {
      {"cvode_adams", fdi::IntegratorMethod::cvode_adams, 1e-3},
      {"cvode_bdf", fdi::IntegratorMethod::cvode_bdf, 1e-3},
      {"arkode_erk", fdi::IntegratorMethod::arkode_erk, 1e-3},
      {"rk4_1ms", fdi::IntegratorMethod::rk4, 1e-3},
      {"rk4_10ms", fdi::IntegratorMethod::rk4, 1e-2},
  };
  const std::pair<const char*, Restarts> modes[] = {
      {"restart_breakpoints", Restarts::breakpoints},
      {"no_restart", Restarts::none},
      {"restart_10ms", Restarts::every_10ms},
  };
  for (const Method& m : methods)
    for (const auto& [mode_name, mode] : modes)
      configure(benchmark::RegisterBenchmark(
                    (std::string("approach/") + m.name + "/" + mode_name).c_str(),
                    [m, mode = mode](benchmark::State& s) { BM_approach(s, m, mode); }),
                benchmark::kMillisecond);
  // Half the reference step: its distance to the reference bounds the reference's own error.
  configure(benchmark::RegisterBenchmark("approach/rk4_0.5ms/restart_breakpoints",
                                         [](benchmark::State& s) {
                                           BM_approach(s, {"rk4_0.5ms", fdi::IntegratorMethod::rk4, 5e-4},
                                                       Restarts::breakpoints);
                                         }),
            benchmark::kMillisecond);

  // The target (cruise.yaml's settings), the same in calm air, and the trade-off of the band
  // and the tolerance (bench/README.md).
  configure(benchmark::RegisterBenchmark("cruise/moderate_turbulence/cvode_adams",
                                         [](benchmark::State& s) { BM_cruise(s, {}); }),
            benchmark::kMillisecond);
  configure(benchmark::RegisterBenchmark(
                "cruise/calm/cvode_adams", [](benchmark::State& s) { BM_cruise(s, {false, 0.0, 0.0}); }),
            benchmark::kMillisecond);
  for (double hz : {1.0, 2.0, 4.0, 8.0, 14.0})
    for (double rtol : {1e-8, 1e-7, 1e-6}) {
      char name[96];
      std::snprintf(name, sizeof name, "cruise/moderate_turbulence/band_%gHz/rtol_%g", hz, rtol);
      configure(benchmark::RegisterBenchmark(
                    name, [hz, rtol](benchmark::State& s) { BM_cruise(s, {true, hz, rtol}); }),
                benchmark::kMillisecond);
    }
  configure(benchmark::RegisterBenchmark(
                "turbulence/sample", [](benchmark::State& s) { BM_turbulence_sample(s, false); }),
            benchmark::kNanosecond);
  configure(benchmark::RegisterBenchmark(
                "turbulence/sample_direct", [](benchmark::State& s) { BM_turbulence_sample(s, true); }),
            benchmark::kNanosecond);

  configure(benchmark::RegisterBenchmark(
                "rhs/rigid_body", [](benchmark::State& s) { BM_rigid_body_rhs(s, false); }),
            benchmark::kNanosecond);
  configure(benchmark::RegisterBenchmark(
                "rhs/rigid_body_with_truth", [](benchmark::State& s) { BM_rigid_body_rhs(s, true); }),
            benchmark::kNanosecond);
  configure(benchmark::RegisterBenchmark("rhs/flight_derivative", BM_flight_rhs),
            benchmark::kNanosecond);
  configure(benchmark::RegisterBenchmark(
                "rhs/cruise_flight_derivative", [](benchmark::State& s) { BM_cruise_rhs(s, false); }),
            benchmark::kNanosecond);
  configure(benchmark::RegisterBenchmark(
                "rhs/cruise_flight_derivative_with_truth", [](benchmark::State& s) { BM_cruise_rhs(s, true); }),
            benchmark::kNanosecond);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("flight", FDI_APPROACH_FLIGHT);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
