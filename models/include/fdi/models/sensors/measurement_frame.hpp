#pragma once
// What the sensors deliver at one base-rate tick, and the names of its values. Estimators see only
// this (docs/design-notes.md, "Estimators see frames only"). SI units and radians throughout.
//
// Every value is one `Signal`: a (channel, sensor) pair in a flat array, so that faults, CSV
// columns, scoring and the estimators all address a value the same way. The order of `Signal` is
// the column order of `fdibench simulate --frames`.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace fdi {

inline constexpr int kAdiruCount = 3;  // triplex air data

// A measured quantity. The first eight come from each of the three ADIRUs (sensors 1..3); the
// others from one unit each (sensor 1).
enum class Channel : std::uint8_t {
  alpha,      // AoA vane, rad
  beta,       // sideslip vane, rad
  ps,         // static pressure, Pa
  pt,         // total (Pitot) pressure, Pa
  tt,         // total air temperature, K
  vtas,       // true airspeed computed by the ADIRU from its own ps, pt, tt, m/s
  cas,        // calibrated airspeed, from its own ps, pt, m/s
  mach,       // Mach number, from its own ps, pt
  fx, fy, fz,         // IRU specific force at the IRU, body axes, m/s^2
  p, q, r,            // IRU body rates (inertial), rad/s
  phi, theta, psi,    // IRU attitude, rad
  gps_vn, gps_ve, gps_vd,  // GPS ground velocity, NED, m/s
  gps_h,                   // GPS altitude, m
  eng_ps, eng_mach, eng_tt,  // engine pseudo-sensors (Alcalay et al.): Pa, -, K
};
inline constexpr int kChannelCount = 24;
inline constexpr int kTriplexChannelCount = 8;  // alpha .. mach

constexpr bool is_triplex(Channel c) { return static_cast<int>(c) < kTriplexChannelCount; }
constexpr int sensor_count(Channel c) { return is_triplex(c) ? kAdiruCount : 1; }

// Flat index of (channel, sensor): triplex channels take 3 slots each (sensor-major within the
// channel: alpha_1, alpha_2, alpha_3, beta_1, ...), the others one.
inline constexpr int kSignalCount = kTriplexChannelCount * kAdiruCount + (kChannelCount - kTriplexChannelCount);

// sensor is 0-based here (sensor 1 of the files and columns is 0).
constexpr int signal_index(Channel c, int sensor = 0) {
  const int ci = static_cast<int>(c);
  return is_triplex(c) ? ci * kAdiruCount + sensor
                       : kTriplexChannelCount * kAdiruCount + (ci - kTriplexChannelCount);
}
constexpr Channel signal_channel(int signal) {
  return signal < kTriplexChannelCount * kAdiruCount
             ? static_cast<Channel>(signal / kAdiruCount)
             : static_cast<Channel>(signal - kTriplexChannelCount * kAdiruCount + kTriplexChannelCount);
}
constexpr int signal_sensor(int signal) {
  return signal < kTriplexChannelCount * kAdiruCount ? signal % kAdiruCount : 0;
}

// "alpha", "gps_vn", ... (the YAML spelling of a channel) and back.
std::string_view channel_name(Channel c);
std::optional<Channel> channel_from_name(std::string_view name);
// "alpha_1" for triplex channels, the channel's name otherwise ("fx_iru", "p_m", ... : the column
// of the frames CSV, docs/sensors.md "Frames CSV").
std::string_view signal_name(int signal);

// Per-value flags.
enum SignalFlag : std::uint8_t {
  kValid = 1u << 0,  // the value is usable (not lost, not NaN, inside the unit's own monitors)
  kFresh = 1u << 1,  // a new sample arrived at this tick (else the value is held from an earlier one)
};

struct MeasurementFrame {
  double t = 0.0;
  std::array<double, kSignalCount> value{};
  std::array<std::uint8_t, kSignalCount> flags{};
  // The flaps' position on the bus (the flap-lever system's own position sensors), in the
  // aircraft's configurations (configuration.hpp: 0 its first, 1 its second, ...): a discrete,
  // known input, not a measurement with errors or faults.
  double configuration = 0.0;

  double operator()(Channel c, int sensor = 0) const { return value[signal_index(c, sensor)]; }
  bool valid(Channel c, int sensor = 0) const { return flags[signal_index(c, sensor)] & kValid; }
  bool fresh(Channel c, int sensor = 0) const { return flags[signal_index(c, sensor)] & kFresh; }
};

}  // namespace fdi

namespace fdi {

// Operational range of a channel (the same for its three sensors): the sensor saturates there, and
// fault magnitudes may be given relative to it: pct_range is % of (max - min), pct_max % of max
// (Van Eykeren & Chu Table 1 gives % of alpha_max).
struct ChannelRange {
  double min = 0.0;
  double max = 0.0;
  double span() const { return max - min; }
};
using ChannelRanges = std::array<ChannelRange, kChannelCount>;

}  // namespace fdi
