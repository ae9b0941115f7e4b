// The one frame -> estimator loop of fdibench run and fdibench estimate (EstimatorBank) against
// the loop written out by hand: the first frame resets every estimator and estimates nothing, every
// later frame steps each one, in the order of the specs. The voter makes the check independent of
// any filter's internals: a step of 0.2 rad on vane 2 shows in its score from the second step on.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "fdi/config/estimator_file.hpp"
#include "fdi/estimators/triplex_voter.hpp"
#include "fdi/runner/estimator_bank.hpp"

namespace fdi {
namespace estimator_bank_test {

MeasurementFrame frame_at(int k, double alpha_2) {
  MeasurementFrame f;
  f.t = 0.01 * k;
  for (int i = 0; i < kAdiruCount; ++i) {
    f.value[signal_index(Channel::vtas, i)] = 230.0;
    f.value[signal_index(Channel::alpha, i)] = i == 1 ? alpha_2 : 0.05;
    f.value[signal_index(Channel::beta, i)] = 0.002;
    for (Channel c : kVotedChannels) f.flags[signal_index(c, i)] = kValid | kFresh;
  }
  return f;
}

std::vector<EstimatorSpec> two_voters() {
  TriplexVoterParams slow, fast;
  fast.confirm_samples = 1;
  return {{"triplex_voter", "slow", slow}, {"triplex_voter", "fast", fast}};
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST(EstimatorBank, TheFirstFrameResetsAndEveryLaterFrameStepsEachEstimatorInOrder) {
  SensorErrorBudget budget;
  budget.base_rate_hz = 100.0;
  const AircraftParams aircraft;
  const EstimatorContext context{budget, aircraft};
  const std::vector<EstimatorSpec> specs = two_voters();

  EstimatorBank bank(specs, context);
  std::vector<std::unique_ptr<Estimator>> by_hand;
  for (const EstimatorSpec& s : specs) by_hand.push_back(build_estimator(s, context));
  ASSERT_EQ(bank.size(), 2u);
  EXPECT_EQ(bank.estimator(1).confirm_samples(), 1);

  const MeasurementFrame first = frame_at(0, 0.05);
  EXPECT_FALSE(bank.feed(first));
  for (const EstimatorOutput* out : bank.outputs()) EXPECT_EQ(out, nullptr);
  for (auto& e : by_hand) e->reset(first);

  for (int k = 1; k < 6; ++k) {
    const MeasurementFrame f = frame_at(k, k >= 2 ? 0.25 : 0.05);
    ASSERT_TRUE(bank.feed(f));
    for (std::size_t i = 0; i < by_hand.size(); ++i) {
      const EstimatorOutput& want = by_hand[i]->step(f);
      const EstimatorOutput& got = *bank.outputs()[i];
      ASSERT_EQ(got.t, f.t);
      ASSERT_EQ(got.sensor_count, want.sensor_count);
      for (int s = 0; s < want.sensor_count; ++s) {
        EXPECT_TRUE(same(got.sensors[s].score, want.sensors[s].score)) << specs[i].name << " step " << k;
        EXPECT_EQ(got.sensors[s].fault, want.sensors[s].fault) << specs[i].name << " step " << k;
      }
    }
  }
  // The step on vane 2 is seen: the fast voter, confirming on one sample, flags it; the default
  // one (51 samples) not yet.
  const int vane_2 = signal_index(Channel::alpha, 1);
  EXPECT_TRUE(bank.outputs()[1]->status(vane_2)->fault);
  EXPECT_FALSE(bank.outputs()[0]->status(vane_2)->fault);
  EXPECT_GT(bank.outputs()[0]->status(vane_2)->score, 0.0);
}

}  // namespace estimator_bank_test
}  // namespace fdi
