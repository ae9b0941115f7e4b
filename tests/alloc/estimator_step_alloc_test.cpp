// Zero heap allocations per step, shown by counting every operator new of the process: every
// estimator of the registry (built from scenarios/estimators/default.yaml) over a recorded frame
// stream of a cruise with the double runaway of Van Eykeren & Chu Fig. 3 (so that flags, exclusions and
// the degraded votes run too), the detection building blocks, and a row of the estimate CSV.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <new>
#include <set>
#include <string>
#include <vector>

#include "allocation_counting/counting_allocator.hpp"
#include "fdi/recorded/estimate_csv.hpp"
#include "fdi/config/estimator_file.hpp"
#include "fdi/config/fault_file.hpp"
#include "fdi/estimators/moving_mean.hpp"
#include "fdi/estimators/sensor_monitor.hpp"
#include "fdi/models/random.hpp"
#include "cruise_frames.hpp"
#include "test_support.hpp"

namespace fdi {
namespace estimator_step_alloc_test {

using test::allocation_count;

// 40 s of the cruise, the runaway on alpha 1 and 2 from 30 s (scenarios/faults/van-eykeren-chu-case-3.yaml).
const test::CruiseFrames& recording() {
  static const test::CruiseFrames rec =
      test::cruise_frames(40.0, 5, load_fault_file(test::source_path("scenarios/faults/van-eykeren-chu-case-3.yaml")));
  return rec;
}

// The counter sees what it should: without this, a broken replacement would pass every test.
TEST(Allocations, TheCounterSeesAnAllocation) {
  // Explicit calls (a new-expression whose result is unused may be elided by the optimiser).
  const std::uint64_t before = allocation_count();
  void* p = ::operator new(64);
  void* q = ::operator new[](128, std::align_val_t{64});
  const std::uint64_t after = allocation_count();
  ::operator delete(p);
  ::operator delete[](q, std::align_val_t{64});
  EXPECT_EQ(after - before, 2u);
  // And a container's buffer, kept alive past the reading.
  const std::uint64_t before_vector = allocation_count();
  std::vector<double> v(1000, 1.0);
  const std::uint64_t after_vector = allocation_count();
  EXPECT_EQ(after_vector - before_vector, 1u);
  EXPECT_EQ(v.back(), 1.0);
}

TEST(Allocations, EveryEstimatorStepsWithoutAllocating) {
  const test::CruiseFrames& rec = recording();
  ASSERT_GT(rec.frames.size(), 3000u);
  const auto specs = load_estimator_file(test::source_path("scenarios/estimators/default.yaml"));
  std::set<std::string> covered;
  for (const EstimatorSpec& spec : specs) {
    const auto est = build_estimator(spec, {rec.budget, rec.aircraft});
    est->reset(rec.frames[0]);
    std::uint64_t flags = 0;
    const std::uint64_t before = allocation_count();
    for (std::size_t k = 1; k < rec.frames.size(); ++k) {
      const EstimatorOutput& out = est->step(rec.frames[k]);
      for (int i = 0; i < out.sensor_count; ++i) flags += out.sensors[i].fault;
    }
    const std::uint64_t allocations = allocation_count() - before;
    EXPECT_EQ(allocations, 0u) << spec.name << " (" << spec.type << "): " << allocations << " allocations in "
                               << rec.frames.size() - 1 << " steps";
    EXPECT_GT(flags, 0u) << spec.name << ": the runaway raised no flag, the fault paths did not run";
    // A second run on the same estimator: reset() does not allocate either.
    const std::uint64_t before_reset = allocation_count();
    est->reset(rec.frames[0]);
    est->step(rec.frames[1]);
    EXPECT_EQ(allocation_count() - before_reset, 0u) << spec.name << ": reset";
    covered.insert(spec.type);
  }
  EXPECT_EQ(covered.size(), estimator_types().size()) << "an estimator type is not in default.yaml";
}

TEST(Allocations, MonitorAndMovingMeanDoNotAllocate) {
  SensorMonitor monitor(MonitorParams{.threshold = 2.0, .confirm_samples = 3, .readmit = true,
                                      .recovery_threshold = 1.0, .recovery_hold_samples = 11});
  MovingMean mean(100);
  Rng rng(1);
  double sink = 0.0;
  const std::uint64_t before = allocation_count();
  for (int k = 0; k < 100000; ++k) {
    const double x = 1.5 * rng.normal();
    mean.push(x);
    sink += mean.mean() + monitor.update(k * 0.01, std::abs(x));
  }
  EXPECT_EQ(allocation_count() - before, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

// The estimate CSV keeps memory flat: once its line buffer has grown, a row allocates nothing.
TEST(Allocations, EstimateCsvRowsDoNotAllocate) {
  const test::CruiseFrames& rec = recording();
  const auto specs = load_estimator_file(test::source_path("scenarios/estimators/default.yaml"));
  const auto voter_spec = std::find_if(specs.begin(), specs.end(), [](const auto& s) { return s.type == "triplex_voter"; });
  ASSERT_NE(voter_spec, specs.end());
  const auto voter = build_estimator(*voter_spec, {rec.budget, rec.aircraft});
  std::ofstream null("/dev/null");
  EstimateCsvWriter writer(null, {"voter"});
  voter->reset(rec.frames[0]);
  std::vector<const EstimatorOutput*> outputs{&voter->step(rec.frames[1])};
  writer.write(rec.frames[1].t, outputs);  // grows the line buffer
  const std::uint64_t before = allocation_count();
  for (std::size_t k = 2; k < rec.frames.size(); ++k) {
    outputs[0] = &voter->step(rec.frames[k]);
    writer.write(rec.frames[k].t, outputs);
  }
  EXPECT_EQ(allocation_count() - before, 0u);
}

}  // namespace estimator_step_alloc_test
}  // namespace fdi
