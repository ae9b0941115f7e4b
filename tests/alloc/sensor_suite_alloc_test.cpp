// Zero heap allocations per frame of the sensor suite (every operator new of the process is
// counted, counting_allocator.cpp): the default suite, all 40 signals, with a fault case that
// exercises the fault stage (spikes, extra noise, stuck, loss, runaway, an oscillation), on a
// recorded truth stream; and a row of the frame CSV.
#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "allocation_counting/counting_allocator.hpp"
#include "fdi/config/flight_file.hpp"
#include "fdi/models/sensors/sensor_suite.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/recorded/frames_csv.hpp"
#include "test_support.hpp"

namespace fdi {
namespace sensor_suite_alloc_test {

using test::allocation_count;

struct Recorded {
  FlightSpec spec;
  std::vector<TruthSample> truth;
};

const Recorded& approach_truth() {
  static const Recorded r = [] {
    Recorded rec;
    rec.spec = load_flight_file(test::source_path("scenarios/flights/approach.yaml"));
    rec.spec.duration_s = 20.0;
    rec.truth = simulate(prepare_flight(rec.spec).setup).samples;
    return rec;
  }();
  return r;
}

FaultCase busy_fault_case() {
  FaultCase fc;
  fc.name = "busy";
  fc.max_detection_time_s = 1.0;
  auto add = [&](Channel c, std::array<bool, 3> sensors, FaultType type, auto&& set) {
    FaultSpec f;
    f.channel = c;
    f.sensors = sensors;
    f.common = false;
    f.type = type;
    f.onset_s = 5.0;
    set(f);
    fc.faults.push_back(f);
  };
  add(Channel::alpha, {true, false, false}, FaultType::spikes, [](FaultSpec& f) {
    f.amplitude = 0.5;
    f.spike_rate_hz = 2.0;
  });
  add(Channel::ps, {false, true, true}, FaultType::extra_noise, [](FaultSpec& f) { f.sigma = 50.0; });
  add(Channel::tt, {true, false, false}, FaultType::stuck, [](FaultSpec&) {});
  add(Channel::pt, {false, false, true}, FaultType::loss, [](FaultSpec& f) { f.end_s = 8.0; });
  add(Channel::q, {true, false, false}, FaultType::runaway, [](FaultSpec& f) { f.rate = 0.01; });
  add(Channel::vtas, {false, true, false}, FaultType::oscillation, [](FaultSpec& f) {
    f.amplitude = 2.0;
    f.frequency_hz = 0.5;
  });
  return fc;
}

TEST(SensorSuiteAllocation, NoneAfterConstruction) {
  const Recorded& r = approach_truth();
  ASSERT_EQ(r.truth.size(), 2001u);
  SensorSuite suite(SensorSuiteSpec{}, sensor_geometry(r.spec.aircraft), r.spec.rate_hz, 7, busy_fault_case());
  int lost = 0;
  const std::uint64_t before = allocation_count();
  for (const TruthSample& s : r.truth) lost += !suite.step(s).valid(Channel::pt, 2);
  const std::uint64_t after = allocation_count();
  EXPECT_EQ(after - before, 0u) << "allocations in " << r.truth.size() << " frames";
  EXPECT_GT(lost, 250);  // the faults did act: Pt 3 lost from 5 to 8 s
}

TEST(FramesCsvAllocation, NoneAfterTheFirstRow) {
  const Recorded& r = approach_truth();
  SensorSuite suite(SensorSuiteSpec{}, sensor_geometry(r.spec.aircraft), r.spec.rate_hz, 7);
  std::ofstream out("/dev/null");
  FramesCsvWriter writer(out);
  writer.write(suite.step(r.truth[0]));  // the line buffer grows to its size once
  const std::uint64_t before = allocation_count();
  for (size_t k = 1; k < r.truth.size(); ++k) writer.write(suite.step(r.truth[k]));
  EXPECT_EQ(allocation_count() - before, 0u);
}

}  // namespace sensor_suite_alloc_test
}  // namespace fdi
