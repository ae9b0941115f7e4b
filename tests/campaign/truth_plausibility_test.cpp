// The plausibility checks of a recorded truth (truth_plausibility.hpp) accept the library's
// flights, turns, wind gradients, turbulence and the approach included (a check that refused a
// real flight would be worse than none), and refuse the same truths with the sign or unit errors
// they are there for. The refusals' exact messages are in recorded_flight_errors_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>

#include "fdi/config/flight_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/simulation.hpp"
#include "fdi/recorded/truth_plausibility.hpp"
#include "test_support.hpp"

namespace fdi {
namespace truth_plausibility_test {

// The truth of a shipped flight as a recorded truth's columns (SI, as the loader leaves them).
RecordedFlight recorded(const std::string& flight) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/" + flight));
  const Trajectory tr = simulate(prepare_flight(spec).setup);
  EXPECT_FALSE(tr.error.has_value()) << flight;
  RecordedFlight r;
  const char* keys[] = {"V_tas", "alpha", "phi", "theta", "fx_cg", "fy_cg", "fz_cg", "vn", "ve", "vd"};
  for (const char* k : keys) r.columns.push_back(RecordedColumn{k, k, {}, {}, FreshRule::every_row, 0.0});
  for (const TruthSample& s : tr.samples) {
    const double v[] = {s.tas_mps,       s.alpha,         s.phi,           s.theta,         s.f_cg_body.x(),
                        s.f_cg_body.y(), s.f_cg_body.z(), s.v_ned_mps.x(), s.v_ned_mps.y(), s.v_ned_mps.z()};
    for (std::size_t i = 0; i < std::size(keys); ++i) r.columns[i].value.push_back(v[i]);
    r.t_s.push_back(s.t);
  }
  return r;
}

std::vector<double>& column(RecordedFlight& r, const char* key) {
  return r.columns[static_cast<std::size_t>(r.find(key))].value;
}

class LibraryFlight : public ::testing::TestWithParam<const char*> {};

TEST_P(LibraryFlight, IsPlausibleAndItsSignAndUnitErrorsAreNot) {
  RecordedFlight r = recorded(GetParam());
  ASSERT_GT(r.rows(), 100);
  const auto ok = truth_plausibility_problem(r, kStandardGravity);
  EXPECT_FALSE(ok.has_value()) << ok->message;

  RecordedFlight load_factor = r;
  for (double& f : column(load_factor, "fz_cg")) f = -f;
  const auto sign = truth_plausibility_problem(load_factor, kStandardGravity);
  ASSERT_TRUE(sign.has_value());
  EXPECT_NE(sign->message.find("+1 g is the load factor's sign"), std::string::npos) << sign->message;

  RecordedFlight in_degrees = r;
  for (double& a : column(in_degrees, "alpha")) a *= kRadToDeg;
  const auto deg = truth_plausibility_problem(in_degrees, kStandardGravity);
  ASSERT_TRUE(deg.has_value());
  EXPECT_EQ(deg->column, "alpha");

  RecordedFlight in_knots = r;
  for (double& v : column(in_knots, "V_tas")) v /= kKtToMps;
  const auto kt = truth_plausibility_problem(in_knots, kStandardGravity);
  // V in kt is V (1 / 0.514 - 1) = 0.94 V above the ground speed: beyond the 120 m/s wind bound
  // from 127 m/s; at approach speeds it is not caught (docs/recorded-flights.md says so).
  std::vector<double> v = column(r, "V_tas");
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  if (v[v.size() / 2] > 135.0) {
    ASSERT_TRUE(kt.has_value());
    EXPECT_EQ(kt->column, "V_tas");
  }
}

INSTANTIATE_TEST_SUITE_P(Flights, LibraryFlight,
                         ::testing::Values("pitch-up.yaml", "sideslip.yaml", "climb-turn.yaml", "takeoff-climb.yaml",
                                           "descent.yaml", "approach-go-around.yaml"));

}  // namespace truth_plausibility_test
}  // namespace fdi
