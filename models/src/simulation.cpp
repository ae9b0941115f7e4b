#include "fdi/models/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fdi/models/atmosphere.hpp"
#include "fdi/models/rigid_body.hpp"

namespace fdi {
namespace {

// The flight as an ODE system: the rigid body driven by the schedule, on one side of its
// breakpoints (the hint).
constexpr double kMaxDuration_s = 86400.0;
constexpr double kMaxRate_hz = 10000.0;

class FlightSystem final : public OdeSystem {
 public:
  FlightSystem(const SimulationSetup& s, const ConfigurationSchedule& configuration)
      : model_(make_flight_model(*s.aircraft, s.environment, *s.commands)),
        scratch_(static_cast<size_t>(model_.layout.size())) {
    model_.configuration = &configuration;  // this run's copy, whose lever moves
  }
  int size() const override { return model_.layout.size(); }
  RhsResult rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    status_ = flight_derivative(model_, t, hint_, y, ydot, nullptr);
    switch (status_) {
      case RhsStatus::ok: return RhsResult::ok;
      case RhsStatus::non_finite_state: return RhsResult::retry;  // a trial state; a smaller step may do
      default: return RhsResult::fail;
    }
  }
  RhsStatus truth(double t, std::span<const double> y, TruthSample& out) {
    return flight_derivative(model_, t, hint_, y, scratch_, &out);
  }
  void set_hint(double h) { hint_ = h; }
  RhsStatus status() const { return status_; }

 private:
  FlightModel model_;
  double hint_ = 0.0;
  RhsStatus status_ = RhsStatus::ok;
  std::vector<double> scratch_;
};

}  // namespace

FlightModel make_flight_model(const SimulationSetup& s) {
  FlightModel m = make_flight_model(*s.aircraft, s.environment, *s.commands);
  m.configuration = &s.configuration;
  return m;
}

std::vector<double> typical_state_magnitudes(const Aircraft& ac, const Environment& env,
                                             const CommandSource& src) {
  const StateLayout layout = make_layout(ac, env, src);
  std::vector<double> m(static_cast<size_t>(layout.size()));
  auto fill = [&](int first, int count, double v) {
    for (int i = 0; i < count; ++i) m[static_cast<size_t>(first + i)] = v;
  };
  fill(state::kPos, 3, 100.0);   // m
  fill(state::kVel, 3, 1.0);     // m/s
  fill(state::kQuat, 4, 1.0);
  fill(state::kOmega, 3, 0.01);  // rad/s
  fill(state::kSurf, 3, 0.01);   // rad
  for (int e = 0; e < ac.engine_count(); ++e)
    m[static_cast<size_t>(state::kThrust + e)] = 0.01 * ac.engine(e).thrust_per_throttle_N;
  fill(layout.environment(), layout.environment_states, 1.0);  // path coordinates, in lengths L
  for (int i = 0; i < layout.command_states; ++i)
    m[static_cast<size_t>(layout.commands() + i)] = src.typical_state(i);
  return m;
}

std::optional<SimError> simulate(const SimulationSetup& s, const TruthSink& sink,
                                 SimulationStats* stats) {
  std::string why;
  if (s.aircraft == nullptr) return SimError{0.0, "no aircraft"};
  if (s.commands == nullptr) return SimError{0.0, "no command source"};
  if (!s.integrator.is_valid(&why)) return SimError{0.0, "integrator: " + why};
  if (!(s.duration_s > 0 && s.duration_s <= kMaxDuration_s) || !(s.rate_hz > 0 && s.rate_hz <= kMaxRate_hz))
    return SimError{0.0, fmt::format("duration must lie in (0, {:g}] s and rate in (0, {:g}] Hz",
                                     kMaxDuration_s, kMaxRate_hz)};
  if (!s.environment.is_valid(&why)) return SimError{0.0, "environment: " + why};
  // This run's lever: the changes fire at the samples where their triggers hold.
  ConfigurationSchedule configuration = s.configuration;
  FlightSystem sys(s, configuration);
  if (static_cast<int>(s.initial_state.size()) != sys.size())
    return SimError{0.0, fmt::format("initial state has {} values, expected {}",
                                     s.initial_state.size(), sys.size())};

  const std::vector<double> typical = typical_state_magnitudes(*s.aircraft, s.environment, *s.commands);
  auto solver = make_ode_solver(sys, s.integrator, typical);

  // Segments end at every input breakpoint (the solver never steps over one: it is the stop time)
  // and, if asked, at a fixed period. The solver restarts at a segment's start when
  // restart_at_breakpoints is set, and always at the fixed period (a discrete-time law).
  struct Bound {
    double t;
    bool restart;
  };
  std::vector<Bound> bounds{{0.0, true}};
  for (double b : s.commands->breakpoints(0.0, s.duration_s))
    bounds.push_back({b, s.integrator.restart_at_breakpoints});
  if (s.integrator.restart_interval_s > 0)
    for (long i = 1;; ++i) {
      const double t = static_cast<double>(i) * s.integrator.restart_interval_s;
      if (t >= s.duration_s - 1e-9) break;
      bounds.push_back({t, true});
    }
  std::sort(bounds.begin(), bounds.end(), [](const Bound& a, const Bound& b) { return a.t < b.t; });
  // A bound that falls on an output time within rounding is put exactly on it (i * 0.01 and
  // k / 100.0 can differ by an ulp), so no one-ulp segment is integrated.
  for (Bound& b : bounds) {
    const double k = std::round(b.t * s.rate_hz);
    if (std::abs(k / s.rate_hz - b.t) < 1e-9) b.t = k / s.rate_hz;
  }
  std::vector<Bound> merged;
  for (const Bound& b : bounds) {
    if (!merged.empty() && std::abs(merged.back().t - b.t) < 1e-9)
      merged.back().restart = merged.back().restart || b.restart;
    else
      merged.push_back(b);
  }
  merged.push_back({s.duration_s, false});

  const long n_samples = static_cast<long>(std::floor(s.duration_s * s.rate_hz + 1e-9)) + 1;
  std::vector<double> y = s.initial_state;
  TruthSample sample;
  long k = 0;
  std::optional<SimError> error;

  auto emit = [&](double t) -> bool {
    RhsStatus st = sys.truth(t, y, sample);
    if (st == RhsStatus::ok &&
        !(sample.altitude_m >= kAtmosphereMinAltitude && sample.altitude_m <= kAtmosphereMaxAltitude))
      st = RhsStatus::outside_atmosphere;
    if (st != RhsStatus::ok) {
      error = SimError{t, to_string(st)};
      return false;
    }
    ++k;
    if (!sink(sample)) return false;
    // A lever move starts the flaps from here: the solver restarts on the new input.
    if (configuration.update(t, sample.cas_mps)) solver->reinit(t, y);
    return true;
  };

  bool running = true;
  for (size_t seg = 0; running && seg + 1 < merged.size(); ++seg) {
    const double a = merged[seg].t, b = merged[seg + 1].t;
    // The schedule is read on this segment's side of its ends, so a sample at a jump shows the
    // left limit, with or without restarts.
    sys.set_hint(0.5 * (a + b));
    if (merged[seg].restart) solver->reinit(a, y);
    if (seg == 0 && !(running = emit(0.0))) break;
    double t_now = a;
    while (running) {
      const double t_sample = static_cast<double>(k) / s.rate_hz;
      const bool sample_here = k < n_samples && t_sample <= b + 1e-9;
      const double target = sample_here ? std::min(t_sample, b) : b;
      if (target > t_now) {
        std::string msg;
        double reached = t_now;
        if (!solver->advance(target, b, y, reached, msg)) {
          const RhsStatus st = sys.status();
          error = SimError{reached, st != RhsStatus::ok ? std::string(to_string(st)) : msg};
          running = false;
          break;
        }
        t_now = target;
      }
      if (!sample_here) break;
      running = emit(t_sample);
    }
  }
  if (stats) {
    stats->integrator = solver->stats();
    stats->samples = k;
  }
  return error;
}

Trajectory simulate(const SimulationSetup& setup) {
  Trajectory tr;
  const double n = setup.duration_s * setup.rate_hz;
  if (n > 0 && n <= kMaxDuration_s * kMaxRate_hz) tr.samples.reserve(static_cast<size_t>(n) + 2);
  tr.error = simulate(
      setup,
      [&](const TruthSample& s) {
        tr.samples.push_back(s);
        return true;
      },
      &tr.stats);
  return tr;
}

}  // namespace fdi
