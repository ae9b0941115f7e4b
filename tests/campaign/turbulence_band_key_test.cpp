// The turbulence block's max_frequency_hz reaches the Dryden field: its band edge in Omega * L is
// 2 pi f L / V at the trim's airspeed (fdi/models/dryden_turbulence.hpp), and a flight file without
// the key keeps the field's default band.
#include <gtest/gtest.h>

#include "fdi/config/flight_file.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/dryden_turbulence.hpp"
#include "test_support.hpp"

namespace fdi {
namespace turbulence_band_key_test {

double expected_band_edge(double f_hz, double tas_mps) {
  return 2.0 * kPi * f_hz * kDrydenHighAltitudeLength_m / tas_mps;
}

TEST(TurbulenceBandKey, ReachesTheField) {
  const FlightSpec spec = load_flight_file(test::data_path("flight_turbulence_band.yaml"));
  ASSERT_TRUE(spec.turbulence.has_value());
  EXPECT_EQ(spec.turbulence->max_frequency_hz, 4.0);
  const PreparedFlight f = prepare_flight(spec);
  ASSERT_TRUE(f.setup.environment.turbulence);
  const double expected = expected_band_edge(4.0, f.trim.truth.tas_mps);
  EXPECT_NEAR(f.setup.environment.turbulence->band_edge(), expected, 1e-12 * expected);
}

TEST(TurbulenceBandKey, AbsentKeyKeepsTheDefaultBand) {
  const FlightSpec spec = load_flight_file(test::source_path("scenarios/flights/cruise.yaml"));
  ASSERT_TRUE(spec.turbulence.has_value());
  EXPECT_EQ(spec.turbulence->max_frequency_hz, DrydenSpec{}.max_frequency_hz);
}

}  // namespace turbulence_band_key_test
}  // namespace fdi
