// Bad numbers in flight (issue 20 §6): every estimator of the registry on a cruise whose frames
// carry NaN and infinite values marked valid, a total dropout of a channel, a sensor stuck at its
// range limit, a whole bus lost for a second and a NaN body rate. At every step its covariance
// stays symmetric positive definite, it never publishes a non-finite consolidated value as a
// valid one, and with every vane lost it says alpha is its model's alone, or that it has none; it
// counts what it refused; after the last bad stretch it is back on the truth.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fdi/config/estimator_file.hpp"
#include "fdi/estimators/airdata_aekf.hpp"
#include "fdi/estimators/ekf_chi2.hpp"
#include "fdi/estimators/kinematic_aekf.hpp"
#include "fdi/estimators/wind_kinematic_aekf.hpp"
#include "fdi/models/sensors/sensor_suite_spec.hpp"
#include "test_support.hpp"
#include "cruise_frames.hpp"

namespace fdi {
namespace bad_numbers_test {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One bad stretch: [from, to) s, what it does to a frame.
struct Stretch {
  const char* what;
  double from_s, to_s;
  std::function<void(MeasurementFrame&)> spoil;
};

void set(MeasurementFrame& f, Channel c, int sensor, double value, bool valid) {
  const int i = signal_index(c, sensor);
  f.value[i] = value;
  f.flags[i] = static_cast<std::uint8_t>(valid ? (f.flags[i] | kValid) : (f.flags[i] & ~kValid));
}

const std::vector<Stretch>& stretches() {
  static const double beta_max = SensorSuiteSpec{}.ranges()[static_cast<int>(Channel::beta)].max;
  static const std::vector<Stretch> s = {
      {"alpha_1 NaN, marked valid", 10.0, 12.0, [](MeasurementFrame& f) { set(f, Channel::alpha, 0, NAN, true); }},
      {"pt_2 +inf and ps_3 -inf, marked valid", 14.0, 15.0,
       [](MeasurementFrame& f) {
         set(f, Channel::pt, 1, kInf, true);
         set(f, Channel::ps, 2, -kInf, true);
       }},
      {"every alpha vane lost", 18.0, 20.0,
       [](MeasurementFrame& f) {
         for (int k = 0; k < 3; ++k) set(f, Channel::alpha, k, NAN, false);
       }},
      {"beta_1 stuck at its range limit", 24.0, 1e9, [](MeasurementFrame& f) { set(f, Channel::beta, 0, beta_max, true); }},
      {"the whole bus lost", 30.0, 31.0,
       [](MeasurementFrame& f) {
         for (int i = 0; i < kSignalCount; ++i) {
           f.value[i] = NAN;
           f.flags[i] &= static_cast<std::uint8_t>(~kValid);
         }
       }},
      {"q NaN, marked valid", 36.0, 36.5, [](MeasurementFrame& f) { set(f, Channel::q, 0, NAN, true); }},
  };
  return s;
}

// 60 s of the cruise, fault-free, spoilt by the stretches.
const test::CruiseFrames& flight() {
  static const test::CruiseFrames rec = test::cruise_frames(60.0, 9, FaultCase{}, [](MeasurementFrame& f) {
    for (const Stretch& b : stretches())
      if (f.t >= b.from_s && f.t < b.to_s) b.spoil(f);
  });
  return rec;
}

// The filter's covariance, for the estimators that keep one.
std::optional<Eigen::MatrixXd> covariance(const Estimator& e) {
  if (auto* k = dynamic_cast<const KinematicAekf*>(&e)) return Eigen::MatrixXd(k->filter().ekf().P());
  if (auto* k = dynamic_cast<const EkfChi2*>(&e)) return Eigen::MatrixXd(k->filter().ekf().P());
  if (auto* k = dynamic_cast<const WindKinematicAekf*>(&e)) return Eigen::MatrixXd(k->filter().P());
  if (auto* k = dynamic_cast<const AirdataAekf*>(&e)) return Eigen::MatrixXd(k->kalman().P());
  return std::nullopt;
}

std::string symmetric_positive_definite(const Eigen::MatrixXd& P) {
  if (!P.allFinite()) return "not finite";
  const double asym = (P - P.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-9 * std::max(1.0, P.cwiseAbs().maxCoeff())) return "not symmetric (" + std::to_string(asym) + ")";
  if (Eigen::LLT<Eigen::MatrixXd>(0.5 * (P + P.transpose())).info() != Eigen::Success) return "not positive definite";
  return "";
}

TEST(BadNumbersInFlight, EveryEstimatorKeepsItsCovarianceAndPublishesNoNaNAsValid) {
  const test::CruiseFrames& f = flight();
  ASSERT_GT(f.frames.size(), 5000u);
  for (const EstimatorSpec& spec : load_estimator_file(test::source_path("scenarios/estimators/default.yaml"))) {
    SCOPED_TRACE(spec.name + " (" + spec.type + ")");
    const auto est = build_estimator(spec, {f.budget, f.aircraft});
    est->reset(f.frames[0]);
    int bad_p = 0, bad_estimates = 0, coasted = 0, lost = 0, unsaid = 0;
    std::string first_bad_p, first_bad_estimate;
    const EstimatorOutput* out = nullptr;
    for (std::size_t k = 1; k < f.frames.size(); ++k) {
      out = &est->step(f.frames[k]);
      if (const auto P = covariance(*est)) {
        const std::string why = symmetric_positive_definite(*P);
        if (!why.empty() && bad_p++ == 0) first_bad_p = "t = " + std::to_string(f.frames[k].t) + ": " + why;
      }
      // In the total loss of the vanes (18-20 s) and of the bus (30-31 s) an estimator either
      // coasts on its model and says so (valid, virtual_sensor), or says it has no value.
      const double t = f.frames[k].t;
      if ((t >= 18.0 && t < 20.0) || (t >= 30.0 && t < 31.0)) {
        const ChannelEstimate* a = out->estimate(Channel::alpha);
        ++(!a->valid ? lost : a->virtual_sensor ? coasted : unsaid);
      }
      for (int i = 0; i < out->estimate_count; ++i) {
        const ChannelEstimate& c = out->estimates[i];
        const bool variance_ok = std::isnan(c.variance) || (std::isfinite(c.variance) && c.variance >= 0.0);
        const bool consistent = c.valid ? std::isfinite(c.value) && variance_ok : std::isnan(c.value) && std::isnan(c.variance);
        if (!consistent && bad_estimates++ == 0)
          first_bad_estimate = "t = " + std::to_string(f.frames[k].t) + ": channel " +
                               std::to_string(static_cast<int>(c.channel)) + " = " + std::to_string(c.value) +
                               ", variance " + std::to_string(c.variance);
      }
    }
    // Back on the truth after the last bad stretch (36.5 s): alpha at the end within 5 sigma of its
    // published variance, or of one vane's specified error (noise and bias) for an estimate
    // without one.
    const ChannelEstimate* alpha = out->estimate(Channel::alpha);
    ASSERT_NE(alpha, nullptr);
    EXPECT_TRUE(alpha->valid);
    const ChannelErrorSpec& vane = f.budget[Channel::alpha];
    const double sigma = std::isnan(alpha->variance) ? std::hypot(vane.noise_sigma, vane.bias_sigma)
                                                     : std::sqrt(alpha->variance);
    EXPECT_LT(std::abs(alpha->value - f.truth.back().alpha), 5.0 * sigma)
        << "alpha " << alpha->value << ", truth " << f.truth.back().alpha << ", sigma " << sigma;
    EXPECT_EQ(unsaid, 0) << "steps with every vane lost where alpha was published as if measured";
    EXPECT_EQ(coasted + lost, 300);
    // A voter has nothing to vote on: it must say so at every one of those steps.
    if (spec.type == "triplex_voter") EXPECT_EQ(lost, 300);
    EXPECT_EQ(bad_p, 0) << "first: " << first_bad_p;
    EXPECT_EQ(bad_estimates, 0) << "first: " << first_bad_estimate;
    EXPECT_GT(out->skipped_measurements, 0) << "the non-finite values marked valid were not counted as refused";
  }
}

}  // namespace bad_numbers_test
}  // namespace fdi
