// Estimation errors of the consolidated channels against known error sequences, and the
// allocation-free step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "allocation_counting/counting_allocator.hpp"
#include "fdi/analysis/run_scorer.hpp"
#include "fdi/models/random.hpp"
#include "scripted_run.hpp"

namespace fdi {
namespace estimation_error_test {

using test::script_time;

struct ErrorReference {
  long n = 0;
  double sum_sq = 0.0, max_abs = 0.0;
  void add(double e) {
    ++n;
    sum_sq += e * e;
    max_abs = std::max(max_abs, std::abs(e));
  }
};

TEST(RunScorerEstimation, RmsAndMaxOverTheRunAndAfterOnsetMatchTheErrors) {
  const double onset = 5.0;
  const FaultTruth truth = test::truth_of({signal_index(Channel::alpha, 0)}, onset, 2.0);
  RunScorer scorer(truth);
  Rng rng(derive_seed(7, "estimation-errors"));
  ErrorReference alpha_all, alpha_after, v_all, v_after;
  for (int k = 0; k < 80; ++k) {
    const double t = script_time(k);
    ChannelValues tv = test::no_truth();
    tv[static_cast<int>(Channel::alpha)] = 0.05 + 0.01 * std::sin(t);
    tv[static_cast<int>(Channel::vtas)] = 230.0 + t;
    const double e_alpha = 1e-3 * rng.normal() + (t >= onset ? 2e-3 : 0.0);
    const double e_v = 0.5 * rng.normal();
    EstimatorOutput out;
    out.t = t;
    out.estimate_count = 3;
    out.estimates[0].channel = Channel::alpha;
    out.estimates[0].publish(tv[static_cast<int>(Channel::alpha)] + e_alpha, 1e-6);
    out.estimates[1].channel = Channel::vtas;
    out.estimates[1].publish(k % 10 == 3 ? kNaN : tv[static_cast<int>(Channel::vtas)] + e_v, 0.25);  // missing at a step
    out.estimates[2].channel = Channel::beta;
    out.estimates[2].publish(0.0, 1e-6);  // no truth for beta: not scored
    scorer.step(out, tv);
    alpha_all.add(e_alpha);
    if (t >= onset) alpha_after.add(e_alpha);
    if (k % 10 != 3) {
      v_all.add(e_v);
      if (t >= onset) v_after.add(e_v);
    }
  }
  const RunScore r = scorer.finish();
  ASSERT_EQ(r.estimation.size(), 3u);
  // (truth + e) - truth is e to within the rounding of the truth's magnitude (230 m/s: ~3e-14).
  const auto check = [](const ErrorStats& s, const ErrorReference& ref) {
    EXPECT_EQ(s.samples, ref.n);
    EXPECT_NEAR(s.rms, std::sqrt(ref.sum_sq / static_cast<double>(ref.n)), 1e-12);
    EXPECT_NEAR(s.max_abs, ref.max_abs, 1e-12);
  };
  EXPECT_EQ(r.estimation[0].channel, Channel::alpha);
  check(r.estimation[0].whole_run, alpha_all);
  check(r.estimation[0].after_onset, alpha_after);
  EXPECT_EQ(r.estimation[1].channel, Channel::vtas);
  check(r.estimation[1].whole_run, v_all);
  check(r.estimation[1].after_onset, v_after);
  EXPECT_EQ(r.estimation[2].channel, Channel::beta);
  EXPECT_EQ(r.estimation[2].whole_run.samples, 0);
  EXPECT_TRUE(std::isnan(r.estimation[2].whole_run.rms));
}

TEST(RunScorerEstimation, ConstantErrorHasThatRmsAndMax) {
  RunScorer scorer(FaultTruth{});  // fault-free: nothing after an onset
  for (int k = 0; k < 10; ++k) {
    ChannelValues tv = test::no_truth();
    tv[static_cast<int>(Channel::alpha)] = 0.1;
    EstimatorOutput out;
    out.t = script_time(k);
    out.estimate_count = 1;
    out.estimates[0].channel = Channel::alpha;
    out.estimates[0].publish(k % 2 ? 0.1 + 0.25 : 0.1 - 0.25, 0.0);  // |e| = 0.25
    scorer.step(out, tv);
  }
  const RunScore r = scorer.finish();
  EXPECT_DOUBLE_EQ(r.estimation[0].whole_run.rms, 0.25);
  EXPECT_DOUBLE_EQ(r.estimation[0].whole_run.max_abs, 0.25);
  EXPECT_EQ(r.estimation[0].after_onset.samples, 0);
}

TEST(RunScorer, StepDoesNotAllocate) {
  const int a1 = signal_index(Channel::alpha, 0);
  RunScorerParams params;
  params.confirm_samples = 5;
  RunScorer scorer(test::truth_of({a1, signal_index(Channel::alpha, 1)}, 2.0, 10.0), params);
  Rng rng(derive_seed(3, "alloc"));
  std::vector<EstimatorOutput> outputs(2000);
  for (int k = 0; k < 2000; ++k) {
    EstimatorOutput& out = outputs[static_cast<std::size_t>(k)];
    out.t = 0.01 * k;
    out.sensor_count = kMaxMonitoredSensors;
    for (int i = 0; i < kMaxMonitoredSensors; ++i) {
      out.sensors[i].signal = i;
      // Rising scores break a record at every step: the record lists fill up to their bounds.
      out.sensors[i].score = 0.001 * k + 1e-4 * rng.uniform01();
      out.sensors[i].fault = k > 500;
    }
    out.estimate_count = 2;
    out.estimates[0].channel = Channel::alpha;
    out.estimates[0].publish(0.01 * rng.normal(), 0.0);
    out.estimates[1].channel = Channel::vtas;
    out.estimates[1].publish(200.0 + rng.normal(), 0.0);
  }
  ChannelValues tv = test::no_truth();
  tv[static_cast<int>(Channel::alpha)] = 0.0;
  tv[static_cast<int>(Channel::vtas)] = 200.0;
  const std::uint64_t before = test::allocation_count();
  for (const EstimatorOutput& out : outputs) scorer.step(out, tv);
  EXPECT_EQ(test::allocation_count() - before, 0u);
  const RunScore r = scorer.finish();
  EXPECT_EQ(r.sensors.size(), static_cast<std::size_t>(kMaxMonitoredSensors));
  EXPECT_EQ(r.sensors[0].fault_records.size(), static_cast<std::size_t>(params.max_fault_records));
  EXPECT_EQ(r.sensors[5].healthy_records.size(), static_cast<std::size_t>(params.max_healthy_records));
}

}  // namespace estimation_error_test
}  // namespace fdi
