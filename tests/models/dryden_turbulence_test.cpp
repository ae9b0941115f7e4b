// MIL-F-8785C Dryden turbulence: the scales against the specification's formulas and exceedance
// table, the unit processes' long-run statistics against the Dryden autocorrelations (the
// specification's, within 10 %, and the band-limited forms the field realises, more
// tightly), the tables against the sums of sinusoids, the analytic derivatives against finite
// differences, the rotational gusts against their derived variances and their defining filters,
// the band edge and table extent against their formulas, and the seeding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdi/models/constants.hpp"
#include "fdi/models/dryden_turbulence.hpp"

namespace fdi {
namespace dryden_turbulence_test {

using TI = TurbulenceIntensity;

constexpr double kFt = kFtToM;

DrydenField field(TI intensity, std::uint64_t seed, double span_m = 44.84) {
  DrydenSpec s;
  s.intensity = intensity;
  s.seed = seed;
  s.span_m = span_m;
  return DrydenField(s);
}

// The Dryden autocorrelations in normalized lag (MIL-F-8785C, Dryden form).
double dryden_correlation(int axis, double lag) {
  return axis == 0 ? std::exp(-lag) : (1.0 - lag / 2.0) * std::exp(-lag);
}

// The one-sided MIL-F-8785C spectra in normalized frequency (unit variance over (0, inf)), written
// here from the specification's two-sided forms, independently of the field's code.
double spectrum_u(double o) { return 2.0 / kPi / (1.0 + o * o); }
double spectrum_vw(double o) { return (1.0 + 3.0 * o * o) / (kPi * (1.0 + o * o) * (1.0 + o * o)); }

// Simpson's rule for f over [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n = 40000) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

// What the field realises: the spectrum kept on its band [lo, hi], rescaled to unit variance. Its
// autocorrelation at a lag, and its integral to `lag` (the integral of cos(o t) over t in
// [0, lag] being sin(o lag) / o).
template <class G>
double band_correlation(G g, double lo, double hi, double lag) {
  return simpson([&](double o) { return g(o) * std::cos(o * lag); }, lo, hi) /
         simpson(g, lo, hi);
}
template <class G>
double band_correlation_integral(G g, double lo, double hi, double lag) {
  return simpson([&](double o) { return g(o) * std::sin(o * lag) / o; }, lo, hi) /
         simpson(g, lo, hi);
}

TEST(DrydenScales, MatchTheExceedanceTableAboveTwoThousandFeet) {
  struct Row {
    double h_ft, light, moderate, severe;
  };
  // MIL-F-8785C, probabilities of exceedance 1e-2, 1e-3, 1e-5, ft/s.
  const Row rows[] = {{3750, 7.4, 10.6, 23.0},  {7500, 6.7, 10.1, 23.6}, {15000, 4.6, 8.0, 22.1},
                      {25000, 2.7, 6.6, 20.0},  {35000, 0.4, 5.0, 16.0}, {45000, 0.0, 4.2, 15.1},
                      {55000, 0.0, 2.7, 12.1}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.h_ft);
    const double h = r.h_ft * kFt;
    const double expected[] = {r.light, r.moderate, r.severe};
    const TI intensities[] = {TI::light, TI::moderate, TI::severe};
    for (int i = 0; i < 3; ++i) {
      const DrydenScales s = dryden_scales(h, intensities[i]);
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(s.sigma_mps[axis], expected[i] * kFt, 1e-12);
        EXPECT_NEAR(s.length_m[axis], 533.4, 1e-9);
      }
    }
  }
  const DrydenScales m35 = dryden_scales(35000 * kFt, TI::moderate);
  EXPECT_NEAR(m35.sigma_mps.x(), 1.524, 1e-12);
  EXPECT_NEAR(m35.length_m.z(), 533.4, 1e-12);
  // Linear between rows; held beyond 55000 ft; 2000 ft lies on the 1750-3750 ft segment.
  EXPECT_NEAR(dryden_scales(30000 * kFt, TI::severe).sigma_mps.y(), 18.0 * kFt, 1e-12);
  EXPECT_NEAR(dryden_scales(70000 * kFt, TI::severe).sigma_mps.z(), 12.1 * kFt, 1e-12);
  EXPECT_NEAR(dryden_scales(2000 * kFt, TI::light).sigma_mps.x(), 2.12217, 1e-9);
  // `none`: no turbulence, but the lengths stay defined for the simulator's xi-dot = V / L.
  const DrydenScales none = dryden_scales(35000 * kFt, TI::none);
  EXPECT_EQ(none.sigma_mps, Vec3::Zero());
  EXPECT_NEAR(none.length_m.x(), 533.4, 1e-9);
}

TEST(DrydenScales, FollowTheLowAltitudeFormulas) {
  // Light at 500 ft: W20 = 15 kt, sigma_w = 1.5 kt, 0.177 + 0.000823 * 500 = 0.5885.
  const DrydenScales s = dryden_scales(500 * kFt, TI::light);
  EXPECT_NEAR(s.sigma_mps.z(), 0.771666666666667, 1e-12);
  EXPECT_NEAR(s.sigma_mps.x(), 0.953962172090088, 1e-12);  // sigma_w / 0.5885^0.4
  EXPECT_DOUBLE_EQ(s.sigma_mps.y(), s.sigma_mps.x());
  EXPECT_NEAR(s.length_m.z(), 152.4, 1e-12);                // L_w = h
  EXPECT_NEAR(s.length_m.x(), 287.931517669529, 1e-9);      // h / 0.5885^1.2
  EXPECT_DOUBLE_EQ(s.length_m.y(), s.length_m.x());
  // Severe: W20 = 45 kt scales every sigma by 3, and no length.
  const DrydenScales sev = dryden_scales(500 * kFt, TI::severe);
  EXPECT_NEAR(sev.sigma_mps.x(), 3.0 * s.sigma_mps.x(), 1e-12);
  EXPECT_EQ(sev.length_m, s.length_m);
  // Below 10 ft the scales hold their 10 ft values (L_w = h would vanish).
  const DrydenScales ten = dryden_scales(10 * kFt, TI::moderate);
  EXPECT_NEAR(ten.length_m.z(), 3.048, 1e-12);
  EXPECT_EQ(dryden_scales(1.0, TI::moderate).length_m, ten.length_m);
  EXPECT_EQ(dryden_scales(-20.0, TI::moderate).sigma_mps, ten.sigma_mps);
  EXPECT_EQ(dryden_dsigma_dh(1.0, TI::moderate), Vec3::Zero());
}

TEST(DrydenScales, AreContinuousThroughTheTransitionBand) {
  for (TI i : {TI::light, TI::moderate, TI::severe}) {
    for (double edge_ft : {10.0, 1000.0, 2000.0}) {
      SCOPED_TRACE(edge_ft);
      const DrydenScales below = dryden_scales(edge_ft * kFt - 1e-7, i);
      const DrydenScales above = dryden_scales(edge_ft * kFt + 1e-7, i);
      // A step of 2e-7 m moves L_u by at most 8 * 2e-7 m (dL_u/dh is largest at 10 ft): no jump.
      EXPECT_NEAR((below.sigma_mps - above.sigma_mps).norm(), 0.0, 1e-8);
      EXPECT_NEAR((below.length_m - above.length_m).norm(), 0.0, 2e-6);
    }
  }
  // Moderate at 1500 ft: halfway between 1000 ft (sigma = 0.1 W20 = 3 kt, L = 1000 ft for all)
  // and 2000 ft (table 9.725 ft/s, L = 1750 ft).
  const DrydenScales mid = dryden_scales(1500 * kFt, TI::moderate);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(mid.sigma_mps[axis], 2.25375666666667, 1e-12);
    EXPECT_NEAR(mid.length_m[axis], 419.1, 1e-9);
  }
}

TEST(DrydenScales, SigmaSlopeMatchesFiniteDifferences) {
  // Away from the breakpoints: low altitude, transition band, two table segments.
  for (double h : {30.0, 152.4, 280.0, 450.0, 2000.0, 6000.0, 12000.0}) {
    for (TI i : {TI::light, TI::severe}) {
      SCOPED_TRACE(h);
      const double dh = 1e-3;
      const Vec3 fd =
          (dryden_scales(h + dh, i).sigma_mps - dryden_scales(h - dh, i).sigma_mps) / (2 * dh);
      const Vec3 slope = dryden_dsigma_dh(h, i);
      EXPECT_NEAR((slope - fd).norm(), 0.0, 1e-9);
      EXPECT_EQ(field(i, 3).dsigma_dh(h), slope);
    }
  }
  EXPECT_LT(dryden_dsigma_dh(100.0, TI::moderate).x(), -1e-4);  // sigma_u falls with h down low
  EXPECT_EQ(dryden_dsigma_dh(100.0, TI::moderate).z(), 0.0);    // sigma_w = 0.1 W20
  EXPECT_EQ(dryden_dsigma_dh(20000.0, TI::moderate), Vec3::Zero());  // held above 55000 ft
}

TEST(DrydenField, UnitProcessesHaveTheDrydenStatistics) {
  // Over xi in [0, 20000] at 0.1: mean, RMS, autocorrelation and integral scale.
  const DrydenField f = field(TI::moderate, 20240611);
  const double lo = f.spec().omega_min, hi = f.band_edge();
  constexpr double kStep = 0.1;
  constexpr int kN = 200001;
  constexpr int kMaxLag = 50;  // integral scale to lag 5
  std::vector<double> x(kN);
  for (int axis = 0; axis < 3; ++axis) {
    SCOPED_TRACE(axis);
    double (*g)(double) = axis == 0 ? spectrum_u : spectrum_vw;
    double mean = 0.0;
    for (int i = 0; i < kN; ++i) {
      x[i] = f.unit(axis, i * kStep);
      mean += x[i];
    }
    mean /= kN;
    std::vector<double> acf(kMaxLag + 1, 0.0);
    for (int lag = 0; lag <= kMaxLag; ++lag) {
      double sum = 0.0;
      for (int i = 0; i + lag < kN; ++i) sum += (x[i] - mean) * (x[i + lag] - mean);
      acf[lag] = sum / (kN - lag);
    }
    const double sigma = std::sqrt(acf[0]);
    // N_eff = T / (2 * integral scale), the integral scales being 1 (u) and 1/2 (v, w).
    const double n_eff = (kN - 1) * kStep / (axis == 0 ? 2.0 : 1.0);
    EXPECT_LT(std::abs(mean), 5.0 * sigma / std::sqrt(n_eff));
    EXPECT_NEAR(sigma, 1.0, 0.1);
    EXPECT_NEAR(sigma, 1.0, 1e-3);  // sum a_k^2 / 2 = 1 holds over a long record
    for (int lag : {5, 10, 20}) {
      const double r = acf[lag] / acf[0];
      EXPECT_NEAR(r, dryden_correlation(axis, lag * kStep), 0.1) << lag;
      EXPECT_NEAR(r, band_correlation(g, lo, hi, lag * kStep), 0.03) << lag;
    }
    double integral = 0.0;
    for (int lag = 1; lag <= kMaxLag; ++lag) integral += 0.5 * (acf[lag - 1] + acf[lag]) / acf[0];
    integral *= kStep;
    // The integral of the Dryden forms to 5: 1 - e^-5 (u); 1/2 + 2 e^-5 (v, w). The correlation
    // length of the specification within 10 %; the band-limited form's within 3 %.
    const double expected = axis == 0 ? 1.0 - std::exp(-5.0) : 0.5 + 2.0 * std::exp(-5.0);
    EXPECT_NEAR(integral / expected, 1.0, 0.1);
    EXPECT_NEAR(integral / band_correlation_integral(g, lo, hi, kMaxLag * kStep), 1.0, 0.03);
  }
}

TEST(DrydenField, AmplitudesCarryUnitVarianceOnTheBand) {
  const DrydenField f = field(TI::light, 5);
  const double lo = f.spec().omega_min, hi = f.band_edge();
  std::vector<double> all;
  for (int axis = 0; axis < 4; ++axis) {
    SCOPED_TRACE(axis);
    const auto& terms = f.terms(axis);
    ASSERT_EQ(terms.size(), 64u);
    double power = 0.0;
    for (size_t k = 0; k < terms.size(); ++k) {
      power += 0.5 * terms[k].amplitude * terms[k].amplitude;
      EXPECT_GE(terms[k].omega, lo);
      EXPECT_LE(terms[k].omega, hi);
      EXPECT_GE(terms[k].phase, 0.0);
      EXPECT_LT(terms[k].phase, 2.0 * kPi);
      if (k > 0) {
        EXPECT_GT(terms[k].omega, terms[k - 1].omega);
      }
      all.push_back(terms[k].omega);
    }
    EXPECT_NEAR(power, axis < 3 ? 1.0 : 0.0, 1e-12);  // the roll process weighs per altitude
  }
  // The four processes interleave a quarter cell apart: no two frequencies closer than a quarter
  // of the cell's logarithm, ln(hi/lo)/64 / 4 (3.4 % for the default band).
  const double quarter = std::log(hi / lo) / 64.0 / 4.0;
  std::sort(all.begin(), all.end());
  for (size_t k = 1; k < all.size(); ++k) {
    EXPECT_GT(std::log(all[k] / all[k - 1]), 0.999 * quarter) << k;
  }
}

// The band's edge is the temporal limit at the reference airspeed, at the 1750 ft scale length:
// there the top term's frequency in time, Omega V / L, lies within one log cell below it.
TEST(DrydenSpec, BandEdgeIsTheTemporalLimitAtTheReferenceAirspeed) {
  DrydenSpec s;
  s.intensity = TI::moderate;
  s.max_frequency_hz = 3.0;
  s.reference_tas_mps = 120.0;
  const double L = 1750.0 * kFt;
  EXPECT_NEAR(s.band_edge(), 2.0 * kPi * 3.0 * L / 120.0, 1e-12);
  const DrydenField f(s);
  EXPECT_EQ(f.band_edge(), s.band_edge());
  const double cell = std::log(f.band_edge() / s.omega_min) / s.components;
  for (int axis = 0; axis < 4; ++axis) {
    const double top_hz = f.terms(axis).back().omega * 120.0 / L / (2.0 * kPi);
    EXPECT_LE(top_hz, 3.0);
    EXPECT_GT(top_hz, 3.0 * std::exp(-cell));
  }
  // Below 2000 ft the scale lengths are shorter, so the same terms reach higher in time.
  EXPECT_LT(dryden_scales(300.0, TI::moderate).length_m.maxCoeff(), L);
  s.omega_max = 50.0;  // an explicit edge in Omega * L takes precedence
  EXPECT_EQ(s.band_edge(), 50.0);
  // The default: 2 Hz at Mach 0.8, 35 000 ft.
  EXPECT_NEAR(DrydenSpec{}.band_edge(), 2.0 * kPi * 2.0 * L / 236.0, 1e-12);
}

// The tables cover [-1, tabulated_xi] with one cell per rad of the top frequency, for the three
// unit processes and the three rotational ones at 1750 ft; beyond, the sums take over.
TEST(DrydenField, TablesCoverThePathTheyAreBuiltFor) {
  DrydenSpec s;
  s.intensity = TI::moderate;
  s.seed = 12;
  s.tabulated_xi = 40.0;
  const DrydenField f(s);
  const double step = 1.0 / f.band_edge();
  const std::size_t cells = static_cast<std::size_t>(std::ceil(41.0 / step));
  EXPECT_EQ(f.table_bytes(), 6 * cells * 8 * sizeof(double));
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(f.unit(axis, 40.5), f.unit_direct(axis, 40.5));
    EXPECT_NE(f.unit(axis, 39.5), f.unit_direct(axis, 39.5));  // from the table
    EXPECT_NEAR(f.unit(axis, 39.5), f.unit_direct(axis, 39.5), 1e-6);
  }
  // The path a flight can fly: 1.5 * duration * V / (the shortest scale length) + 8, at most
  // 65 536 cells a table.
  DrydenSpec c;
  c.reference_tas_mps = 236.0;
  EXPECT_NEAR(dryden_path_extent(c, 1800.0, 35000 * kFt), 1.5 * 1800.0 * 236.0 / 533.4 + 8.0, 1e-9);
  c.reference_tas_mps = 80.0;
  EXPECT_NEAR(dryden_path_extent(c, 60.0, 500 * kFt), 1.5 * 60.0 * 80.0 / 152.4 + 8.0, 1e-9);
  EXPECT_NEAR(dryden_path_extent(c, 1500.0, 35 * kFt), 65536.0 / c.band_edge(), 1e-9);
}

// Table and sums agree everywhere on the tables, for every output of sample(): at 35 000 ft
// (every process from a table) and at 500 ft (the rotational gusts from the sums, L != 1750 ft).
TEST(DrydenField, TablesMatchTheSumsOfSinusoids) {
  const DrydenField f = field(TI::severe, 31);
  for (double h : {35000 * kFt, 500 * kFt}) {
    SCOPED_TRACE(h);
    const DrydenScales sc = f.scales(h);
    const Vec3 sigma_rates = dryden_rate_sigmas(h, TI::severe, 44.84);
    Vec3 gust = Vec3::Zero(), slope = Vec3::Zero(), rates = Vec3::Zero();
    for (int i = 0; i < 20000; ++i) {
      const double x = 0.012817 * i - 0.9;
      const Vec3 xi(x, 1.03 * x + 0.5, 0.97 * x + 0.25);
      const DrydenField::Sample a = f.sample(xi, h), b = f.sample_direct(xi, h);
      gust = gust.cwiseMax((a.gust_G_mps - b.gust_G_mps).cwiseAbs().cwiseQuotient(sc.sigma_mps));
      slope = slope.cwiseMax(
          (a.dgust_dxi_G_mps - b.dgust_dxi_G_mps).cwiseAbs().cwiseQuotient(sc.sigma_mps));
      rates = rates.cwiseMax(
          (a.rates_gust_radps - b.rates_gust_radps).cwiseAbs().cwiseQuotient(sigma_rates));
    }
    // Relative to sigma (slopes: to sigma per unit xi).
    EXPECT_LT(gust.maxCoeff(), 1e-7);
    EXPECT_LT(slope.maxCoeff(), 3e-6);  // 7e-7 of the slopes' RMS (4.2 sigma for u)
    EXPECT_LT(rates.maxCoeff(), 1e-6);
    EXPECT_GT(gust.maxCoeff(), 0.0);  // the tables were used
  }
}

TEST(DrydenField, DerivativesMatchFiniteDifferences) {
  const DrydenField f = field(TI::severe, 77);
  for (int axis = 0; axis < 3; ++axis) {
    for (double xi : {0.0, 0.37, 12.5, 987.654, 12345.6}) {
      const double d = 1e-5;
      const double fd = (f.unit(axis, xi + d) - f.unit(axis, xi - d)) / (2 * d);
      EXPECT_NEAR(f.unit_derivative(axis, xi), fd, 1e-5 * (1.0 + std::abs(fd)))
          << axis << " " << xi;
    }
  }
  // sample() assembles sigma(h) unit(xi), sigma(h) unit'(xi) and sigma'(h) unit(xi).
  const Vec3 xi(3.1, 47.2, 105.9);
  for (double h : {120.0, 400.0, 4000.0}) {
    SCOPED_TRACE(h);
    const DrydenField::Sample s = f.sample(xi, h);
    const DrydenScales sc = f.scales(h);
    const Vec3 slope = f.dsigma_dh(h);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(s.gust_G_mps[axis], sc.sigma_mps[axis] * f.unit(axis, xi[axis]), 1e-12);
      EXPECT_NEAR(s.dgust_dxi_G_mps[axis], sc.sigma_mps[axis] * f.unit_derivative(axis, xi[axis]),
                  1e-11);
      EXPECT_NEAR(s.dgust_dh_G_per_s[axis], slope[axis] * f.unit(axis, xi[axis]), 1e-14);
    }
    const double dh = 1e-3;
    const Vec3 fd = (f.sample(xi, h + dh).gust_G_mps - f.sample(xi, h - dh).gust_G_mps) / (2 * dh);
    EXPECT_NEAR((s.dgust_dh_G_per_s - fd).norm(), 0.0, 1e-9);
  }
}

TEST(DrydenField, RotationalGustsHaveTheirDerivedVariance) {
  // 35000 ft, moderate, A300 span: beta_q = 4b/(pi L_w) = 0.107; and 150 m, where L_v != L_w.
  for (double h : {35000 * kFt, 150.0}) {
    SCOPED_TRACE(h);
    const DrydenField f = field(TI::moderate, 99);
    constexpr int kN = 25000;
    Vec3 square = Vec3::Zero();
    for (int i = 0; i < kN; ++i) {
      const double x = 0.1 * i;
      square += f.sample(Vec3(x, x, x), h).rates_gust_radps.cwiseAbs2();
    }
    const Vec3 sigma = (square / kN).cwiseSqrt();
    const Vec3 derived = dryden_rate_sigmas(h, TI::moderate, 44.84);
    // Within 10 % of the specification, and within 3 %: the band's share is restored (rate_gains
    // for q and r, the per-altitude normalization for p), so only the finite record differs.
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(sigma[k] / derived[k], 1.0, 0.1) << k;
      EXPECT_NEAR(sigma[k] / derived[k], 1.0, 0.03) << k;
    }
  }
  // The closed forms at 35000 ft: sigma_p = (sigma_w/L_w) sqrt(0.4 pi) beta_q^(-2/3) and
  // sigma_q = (sigma_w/L_w) sqrt((3 + 2 beta) / (2 beta (1 + beta)^2)).
  const double beta = 4.0 * 44.84 / (kPi * 533.4);
  const Vec3 d35 = dryden_rate_sigmas(35000 * kFt, TI::moderate, 44.84);
  EXPECT_NEAR(d35.x(), 1.524 / 533.4 * std::sqrt(0.4 * kPi) * std::pow(beta, -2.0 / 3.0), 1e-15);
  EXPECT_NEAR(d35.x(), 0.014208, 1e-6);
  EXPECT_NEAR(d35.y(), 0.0099999, 1e-6);
  EXPECT_NEAR(d35.y(),
              1.524 / 533.4 * std::sqrt((3 + 2 * beta) / (2 * beta * (1 + beta) * (1 + beta))),
              1e-15);
}

// The gains that restore sigma_q and sigma_r: the full variance of the lagged slope over what the
// band keeps, by quadrature of the MIL-F-8785C spectrum (independent of the drawn terms, so they
// agree to the rectangle rule's accuracy, a few percent).
TEST(DrydenField, RateGainsRestoreTheVarianceBeyondTheBand) {
  const DrydenField f = field(TI::light, 6);
  const double lo = f.spec().omega_min, hi = f.band_edge();
  for (double h : {35000 * kFt, 100.0}) {
    SCOPED_TRACE(h);
    const DrydenScales sc = f.scales(h);
    const Vec3 gains = f.rate_gains(h);
    EXPECT_EQ(gains.x(), 1.0);
    const double betas[] = {4 * 44.84 / (kPi * sc.length_m.z()),
                            3 * 44.84 / (kPi * sc.length_m.y())};
    for (int k = 0; k < 2; ++k) {
      const double b = betas[k];
      auto slope = [b](double o) { return o * o * spectrum_vw(o) / (1.0 + o * o * b * b); };
      const double full = (3 + 2 * b) / (2 * b * (1 + b) * (1 + b));
      const double kept = simpson(slope, lo, hi, 200000);
      EXPECT_NEAR(gains[k + 1], std::sqrt(full / kept), 0.03 * std::sqrt(full / kept)) << k;
      EXPECT_GT(gains[k + 1], 1.0);
    }
  }
}

TEST(DrydenField, PitchAndYawGustsSatisfyTheirFilters) {
  // MIL-F-8785C lags, here with the signs of the air's equivalent rates (header) and the gains
  // that restore their variance:
  //   q_g + (4b/pi) dq_g/dx = -g_q dw_g/dx,   r_g + (3b/pi) dr_g/dx = +g_r dv_g/dx,
  // with d/dx = (1/L) d/dxi along each component's own xi. Exact on the sums (sample_direct);
  // the tables agree with them to 1e-6 (TablesMatchTheSumsOfSinusoids).
  const double b = 44.84;
  const DrydenField f = field(TI::severe, 4242, b);
  for (double h : {100.0, 800.0, 9000.0}) {
    const DrydenScales sc = f.scales(h);
    const Vec3 g = f.rate_gains(h);
    for (double x : {0.0, 1.7, 63.0, 4321.0}) {
      SCOPED_TRACE(x);
      const Vec3 xi(x, x + 5.0, x + 11.0);
      const DrydenField::Sample s = f.sample_direct(xi, h);
      const double d = 1e-6;
      const Vec3 dw(0, 0, d), dv(0, d, 0);
      const double dq_dx = (f.sample_direct(xi + dw, h).rates_gust_radps.y() -
                            f.sample_direct(xi - dw, h).rates_gust_radps.y()) /
                           (2 * d * sc.length_m.z());
      const double dr_dx = (f.sample_direct(xi + dv, h).rates_gust_radps.z() -
                            f.sample_direct(xi - dv, h).rates_gust_radps.z()) /
                           (2 * d * sc.length_m.y());
      const double dwg_dx = s.dgust_dxi_G_mps.z() / sc.length_m.z();
      const double dvg_dx = s.dgust_dxi_G_mps.y() / sc.length_m.y();
      const double scale = std::abs(dwg_dx) + std::abs(dvg_dx) + 1e-3;
      EXPECT_NEAR(s.rates_gust_radps.y() + 4 * b / kPi * dq_dx, -g.y() * dwg_dx, 1e-6 * scale);
      EXPECT_NEAR(s.rates_gust_radps.z() + 3 * b / kPi * dr_dx, g.z() * dvg_dx, 1e-6 * scale);
    }
  }
}

TEST(DrydenField, RollProcessHasItsLorentzianCorrelation) {
  // p_g / sigma_p along xi_w: one-sided spectrum ~ 1/(1 + (Omega/c)^2), c = pi L_w/(4b), whose
  // autocorrelation is exp(-c |xi|) over the whole spectrum. The default band (2 Hz, Omega * L =
  // 28.4, three corners) keeps 80 % of that spectrum, so the field follows the band-limited
  // Lorentzian; with the band of 14 Hz (Omega * L = 199) it follows exp(-c |xi|) itself.
  const double h = 35000 * kFt;
  const double c = kPi * 533.4 / (4 * 44.84);
  auto lorentz = [c](double o) { return 1.0 / (1.0 + o * o / (c * c)); };
  for (double max_hz : {2.0, 14.0}) {
    SCOPED_TRACE(max_hz);
    DrydenSpec s;
    s.intensity = TI::light;
    s.seed = 8;
    s.max_frequency_hz = max_hz;
    s.tabulated_xi = 16.0;
    const DrydenField f(s);
    constexpr double kStep = 0.01;
    constexpr int kN = 100000;
    std::vector<double> x(kN);
    for (int i = 0; i < kN; ++i) x[i] = f.unit_roll(i * kStep, h);
    double r0 = 0.0;
    for (double v : x) r0 += v * v;
    r0 /= kN;
    EXPECT_NEAR(r0, 1.0, 0.02);
    for (int lag : {5, 11, 22}) {  // about 1/2, 1 and 2 correlation lengths (1/c = 0.107)
      double r = 0.0;
      for (int i = 0; i + lag < kN; ++i) r += x[i] * x[i + lag];
      r /= (kN - lag);
      const double band = band_correlation(lorentz, s.omega_min, f.band_edge(), lag * kStep);
      EXPECT_NEAR(r / r0, band, 0.05) << lag;
      if (max_hz > 10.0) {
        EXPECT_NEAR(r / r0, std::exp(-c * lag * kStep), 0.05) << lag;
      }
    }
  }
  // sample() scales it by sigma_p.
  const DrydenField f = field(TI::light, 8);
  const Vec3 xi(1.0, 2.0, 3.0);
  EXPECT_NEAR(f.sample(xi, h).rates_gust_radps.x(),
              dryden_rate_sigmas(h, TI::light, 44.84).x() * f.unit_roll(3.0, h), 1e-15);
}

TEST(DrydenField, SeedNamesTheField) {
  const DrydenField a = field(TI::moderate, 1), a2 = field(TI::moderate, 1);
  const DrydenField b = field(TI::moderate, 2);
  double ab = 0.0, aa = 0.0, bb = 0.0, max_diff = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double x = 0.5 * i;
    const Vec3 xi(x, 0.7 * x, 1.3 * x);
    const DrydenField::Sample sa = a.sample(xi, 3000.0), sa2 = a2.sample(xi, 3000.0);
    EXPECT_EQ(sa.gust_G_mps, sa2.gust_G_mps);
    EXPECT_EQ(sa.dgust_dxi_G_mps, sa2.dgust_dxi_G_mps);
    EXPECT_EQ(sa.rates_gust_radps, sa2.rates_gust_radps);
    const double ua = a.unit(2, x), ub = b.unit(2, x);
    ab += ua * ub;
    aa += ua * ua;
    bb += ub * ub;
    max_diff = std::max(max_diff, std::abs(ua - ub));
  }
  EXPECT_GT(max_diff, 1.0);
  EXPECT_LT(std::abs(ab) / std::sqrt(aa * bb), 0.2);  // unrelated realizations
  // The intensity only scales the field: the same seed gives the same unit processes.
  const DrydenField light = field(TI::light, 1);
  EXPECT_EQ(light.unit(0, 12.3), a.unit(0, 12.3));
}

TEST(DrydenField, NoTurbulenceIsZero) {
  const DrydenField f = field(TI::none, 3);
  const DrydenField::Sample s = f.sample(Vec3(1, 2, 3), 500.0);
  EXPECT_EQ(s.gust_G_mps, Vec3::Zero());
  EXPECT_EQ(s.dgust_dxi_G_mps, Vec3::Zero());
  EXPECT_EQ(s.dgust_dh_G_per_s, Vec3::Zero());
  EXPECT_EQ(s.rates_gust_radps, Vec3::Zero());
  EXPECT_NE(f.unit(0, 1.0), 0.0);  // the unit processes exist regardless
}

TEST(DrydenField, GustFrameRotatesAboutDown) {
  // Heading east: u points east, v (to its right) south, w down.
  const double east = kPi / 2;
  EXPECT_NEAR((gust_G_to_ned(Vec3(1, 0, 0), east) - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((gust_G_to_ned(Vec3(0, 1, 0), east) - Vec3(-1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((gust_G_to_ned(Vec3(0, 0, 1), east) - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  DrydenSpec s;
  s.heading_rad = -0.6;
  const DrydenField f(s);
  const Vec3 v(1.5, -0.3, 0.8);
  EXPECT_NEAR((f.to_ned(v) - gust_G_to_ned(v, -0.6)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.to_ned(v).norm(), v.norm(), 1e-15);
  EXPECT_NEAR(gust_G_to_ned(Vec3(1, 0, 0), -0.6).x(), std::cos(-0.6), 1e-15);
}

TEST(DrydenSpec, RefusesBadSpecsWithReasons) {
  auto why_of = [](DrydenSpec s) {
    std::string why;
    EXPECT_FALSE(s.is_valid(&why));
    return why;
  };
  std::string why;
  EXPECT_TRUE(DrydenSpec{}.is_valid(&why));
  DrydenSpec s;
  s.intensity = static_cast<TI>(7);
  EXPECT_EQ(why_of(s), "turbulence intensity must be none, light, moderate or severe");
  s = {};
  s.span_m = 0.0;
  EXPECT_EQ(why_of(s), "wing span must be positive");
  s.span_m = INFINITY;
  EXPECT_EQ(why_of(s), "wing span must be positive");
  s = {};
  s.heading_rad = NAN;
  EXPECT_EQ(why_of(s), "mean heading must be finite");
  s = {};
  s.components = 0;
  EXPECT_EQ(why_of(s), "turbulence components must lie within 1 and 4096");
  s.components = 5000;
  EXPECT_EQ(why_of(s), "turbulence components must lie within 1 and 4096");
  s = {};
  s.omega_min = 0.0;
  EXPECT_EQ(why_of(s), "turbulence omega_min must be positive");
  s = {};
  s.omega_max = -1.0;
  EXPECT_EQ(why_of(s), "turbulence omega_max must be zero (from max_frequency_hz) or positive");
  s.omega_max = INFINITY;
  EXPECT_EQ(why_of(s), "turbulence omega_max must be zero (from max_frequency_hz) or positive");
  s = {};
  s.omega_max = s.omega_min;
  EXPECT_EQ(why_of(s), "turbulence band edge (Omega * L) must exceed omega_min");
  s = {};
  s.max_frequency_hz = 0.0;
  EXPECT_EQ(why_of(s), "turbulence max_frequency_hz must be positive");
  s.omega_max = 20.0;  // not used then
  EXPECT_TRUE(s.is_valid(&why));
  s = {};
  s.reference_tas_mps = -5.0;
  EXPECT_EQ(why_of(s), "turbulence reference airspeed must be positive");
  s = {};
  s.max_frequency_hz = 1e-6;
  EXPECT_EQ(why_of(s), "turbulence band edge (Omega * L) must exceed omega_min");
  const char* kTooBig =
      "turbulence tabulated_xi must be non-negative, with at most 5e6 cells a table (tabulated_xi * "
      "band edge)";
  s = {};
  s.tabulated_xi = -1.0;
  EXPECT_EQ(why_of(s), kTooBig);
  s.tabulated_xi = 1e6;
  EXPECT_EQ(why_of(s), kTooBig);
  s.tabulated_xi = NAN;
  EXPECT_EQ(why_of(s), kTooBig);
  s = {};
  s.span_m = -3.0;
  try {
    DrydenField f(s);
    ADD_FAILURE() << "constructed from a bad spec";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "dryden turbulence: wing span must be positive");
  }
  const DrydenField f(DrydenSpec{});
  EXPECT_THROW(f.unit(3, 0.0), std::out_of_range);
  EXPECT_THROW(f.unit_direct(4, 0.0), std::out_of_range);
  EXPECT_THROW(f.terms(4), std::out_of_range);
}

}  // namespace dryden_turbulence_test
}  // namespace fdi
