// Alcalay et al.'s shipped scenario (docs/alcalay-results.md): both campaigns load with what their
// comments say (flight, fault times shifted by the paper's 80 s, estimators, run counts), and the
// first minute of its climb flies in the file's atmosphere profile: Ps and Ts of the truth from
// the rows at each altitude, the lift-off on the schedule's 160 kt, the probes inside their range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fdi/models/constants.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/runner/loaded_campaign.hpp"
#include "fdi/runner/run_table.hpp"
#include "test_support.hpp"

namespace fdi {
namespace alcalay_scenario_test {

bool has_type(const LoadedCampaign& c, const std::string& type) {
  return std::any_of(c.estimators.begin(), c.estimators.end(), [&](const EstimatorSpec& e) { return e.type == type; });
}

TEST(AlcalayScenario, TheSuccessiveFaultCampaignFliesFiftyMinutesWithThePapersTimesLessEightySeconds) {
  const LoadedCampaign c = load_campaign(test::source_path("scenarios/campaigns/alcalay-successive-faults.yaml"));
  ASSERT_EQ(c.flights.size(), 1u);
  EXPECT_DOUBLE_EQ(c.flights[0].duration_s, 3000.0 - 80.0);
  ASSERT_EQ(c.fault_cases.size(), 3u);
  for (int k = 0; k < 2; ++k) {  // per minute, then the literal reading
    const FaultCase& f = c.fault_cases[static_cast<size_t>(k)];
    ASSERT_EQ(f.faults.size(), 2u);
    EXPECT_DOUBLE_EQ(f.faults[0].onset_s, 115.0 - 80.0);
    EXPECT_DOUBLE_EQ(f.faults[1].onset_s, 250.0 - 80.0);
    EXPECT_DOUBLE_EQ(*f.faults[1].end_s, 2115.0 - 80.0);
    EXPECT_DOUBLE_EQ(f.faults[0].rate, (k == 0 ? 60.0 / 60.0 : 60.0) * 100.0);  // hPa/min or /s, in Pa/s
    EXPECT_DOUBLE_EQ(f.faults[1].rate, (k == 0 ? 100.0 / 60.0 : 100.0) * 100.0);
  }
  EXPECT_TRUE(c.fault_cases[2].faults.empty());
  EXPECT_TRUE(has_type(c, "airdata_aekf"));
  EXPECT_TRUE(has_type(c, "kinematic_aekf"));
  EXPECT_TRUE(has_type(c, "triplex_voter"));
  EXPECT_EQ(build_run_table(c.spec).runs.size(), 3u);
}

TEST(AlcalayScenario, TheIsolatedFaultCampaignCoversTheEnvelopeFromHighLiftToClean) {
  const LoadedCampaign c = load_campaign(test::source_path("scenarios/campaigns/alcalay-isolated-faults.yaml"));
  const RunTable t = build_run_table(c.spec);
  EXPECT_EQ(t.samples.size(), 10u * 4u);  // points x corners of mass and lift slope
  EXPECT_EQ(t.runs.size(), 40u * 8u);     // seven fault cases and the fault-free set
  double mach_lo = 1.0, mach_hi = 0.0;
  for (const auto& s : t.samples)
    for (const auto& v : s.values)
      if (v.name == "mach") mach_lo = std::min(mach_lo, v.value), mach_hi = std::max(mach_hi, v.value);
  EXPECT_LT(mach_lo, 0.249);  // the b747 model's flaps-20 data ...
  EXPECT_GT(mach_hi, 0.65);   // ... and its clean data
  for (const FaultCase& f : c.fault_cases)
    for (const FaultSpec& s : f.faults) EXPECT_DOUBLE_EQ(s.onset_s, 120.0) << f.name;
}

TEST(AlcalayScenario, TheClimbFliesInTheFilesAtmosphereProfile) {
  FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/alcalay-climb-cruise.yaml"));
  const AtmosphereProfile& p = spec.environment.atmosphere_profile;
  ASSERT_EQ(p.table.size(), 6u);
  EXPECT_DOUBLE_EQ(p.table[0].offsets.delta_isa_K, -36.0);
  EXPECT_DOUBLE_EQ(p.table[2].offsets.baro_correction_m, 900.0);
  spec.duration_s = 60.0;  // the first minute, to 600 m, in calm air (the gusts move the CAS)
  spec.turbulence.reset();
  spec.rate_hz = 10.0;
  const PreparedFlight f = prepare_flight(spec);
  const Trajectory tr = simulate(f.setup);
  ASSERT_FALSE(tr.error) << tr.error->reason;
  double h_max = 0.0;
  for (const TruthSample& s : tr.samples) {
    // Below 1 500 m: the first two rows, linear in between.
    const double w = s.altitude_m / 1500.0, d = -36.0 - 3.0 * w, zc = 500.0 + 200.0 * w;
    const double zp = s.altitude_m / (1.0 + d / kIsaT0) - zc;  // Alcalay et al. eq. (4)
    const double ps = kIsaP0 * std::pow(1.0 - kIsaLapse * zp / kIsaT0, kStandardGravity / (kGasConstantAir * kIsaLapse));
    ASSERT_NEAR(s.p_static_Pa, ps, 1e-9 * ps) << s.t;
    ASSERT_NEAR(s.T_static_K, kIsaT0 - kIsaLapse * s.altitude_m + d, 1e-9) << s.t;
    EXPECT_LT(s.p_static_Pa, 110000.0);  // the probes' full scale (scenarios/sensors/default.yaml)
    h_max = std::max(h_max, s.altitude_m);
  }
  EXPECT_GT(h_max, 400.0);
  EXPECT_LT(h_max, 1500.0);
  EXPECT_NEAR(tr.samples.front().cas_mps / kKtToMps, 160.0, 1.0);  // V2 + 10 kt in this air
}

}  // namespace alcalay_scenario_test
}  // namespace fdi
