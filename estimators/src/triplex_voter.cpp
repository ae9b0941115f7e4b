#include "fdi/estimators/triplex_voter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdi {
namespace {

int count(const SensorMask& m) { return int{m[0]} + int{m[1]} + int{m[2]}; }

// Confirmations and holds longer than this are a typo (ten hours of 100 Hz frames).
constexpr int kMaxSamples = 3'600'000;

}  // namespace

bool TriplexVoterParams::is_valid(std::string* why) const {
  auto fail = [&](std::string msg) {
    if (why) *why = std::move(msg);
    return false;
  };
  if (!(std::isfinite(angle_threshold_rad) && angle_threshold_rad > 0.0))
    return fail(fmt::format("angle_threshold_rad must be a positive number, got {}", angle_threshold_rad));
  if (!(std::isfinite(speed_threshold_mps) && speed_threshold_mps > 0.0))
    return fail(fmt::format("speed_threshold_mps must be a positive number, got {}", speed_threshold_mps));
  if (!(confirm_samples >= 1 && confirm_samples <= kMaxSamples))
    return fail(fmt::format("confirm_samples must be in [1, {}], got {}", kMaxSamples, confirm_samples));
  if (readmit) {
    if (!(recovery_threshold > 0.0 && recovery_threshold <= 1.0))
      return fail(fmt::format("recovery_threshold must be in (0, 1], got {}", recovery_threshold));
    if (!(recovery_hold_samples >= 1 && recovery_hold_samples <= kMaxSamples))
      return fail(fmt::format("recovery_hold_samples must be in [1, {}], got {}", kMaxSamples,
                              recovery_hold_samples));
  }
  return true;
}

double median_of_admitted(const std::array<double, kAdiruCount>& x, const SensorMask& admitted) {
  double v[kAdiruCount];
  int n = 0;
  for (int i = 0; i < kAdiruCount; ++i)
    if (admitted[i]) v[n++] = x[i];
  switch (n) {
    case 3: return std::max(std::min(v[0], v[1]), std::min(std::max(v[0], v[1]), v[2]));
    case 2: return 0.5 * (v[0] + v[1]);
    case 1: return v[0];
    default: return kNaN;
  }
}

double median_variance_factor(int n) {
  switch (n) {
    case 3: return 1.0 - std::sqrt(3.0) / kPi;
    case 2: return 0.5;
    case 1: return 1.0;
    default: return kNaN;
  }
}

double deviation_variance_factor(int n, bool inside) {
  if (!inside) return 1.0 + median_variance_factor(n);
  switch (n) {
    // Var(x_i) + Var(med) - 2 Cov(x_i, med), Cov = Cov(mean, med) = Var(mean) = 1/3 (by symmetry
    // the three covariances are equal, and median - mean is independent of the mean for normals).
    case 3: return 1.0 + median_variance_factor(3) - 2.0 / 3.0;
    case 2: return 0.5;  // x_i - (x_i + x_j)/2 = (x_i - x_j)/2
    default: return kNaN;
  }
}

TriplexVoter::TriplexVoter(const TriplexVoterParams& params, const SensorErrorBudget& budget)
    : params_(params) {
  std::string why;
  if (!params_.is_valid(&why)) throw std::invalid_argument("triplex_voter: " + why);
  // Scores are |x_i - voted| / threshold, so that one monitor setting serves every channel and
  // the score reads as "multiples of the tuned threshold" in every output.
  MonitorParams m;
  m.threshold = 1.0;
  m.confirm_samples = params_.confirm_samples;
  m.readmit = params_.readmit;
  m.recovery_threshold = params_.recovery_threshold;
  m.recovery_hold_samples = params_.recovery_hold_samples;
  for (std::size_t k = 0; k < kVotedChannels.size(); ++k) {
    ChannelVote& c = channels_[k];
    c.channel = kVotedChannels[k];
    c.inverse_threshold =
        1.0 / (c.channel == Channel::vtas ? params_.speed_threshold_mps : params_.angle_threshold_rad);
    const ChannelErrorSpec& e = budget[c.channel];
    c.sensor_variance = e.noise_sigma * e.noise_sigma + e.bias_sigma * e.bias_sigma;
    c.scale_sigma = e.scale_sigma;
    c.monitor.fill(SensorMonitor(m));
  }
  reset(MeasurementFrame{});  // the output records named even before the first run
}

void TriplexVoter::reset(const MeasurementFrame& first) {
  out_ = EstimatorOutput{};
  out_.t = first.t;
  out_.sensor_count = static_cast<int>(kVotedChannels.size()) * kAdiruCount;
  out_.estimate_count = static_cast<int>(kVotedChannels.size());
  for (std::size_t k = 0; k < channels_.size(); ++k) {
    ChannelVote& c = channels_[k];
    for (int i = 0; i < kAdiruCount; ++i) {
      c.monitor[i].reset();
      SensorStatus& s = out_.sensors[k * kAdiruCount + i];
      s.signal = signal_index(c.channel, i);
      s.threshold = 1.0;
    }
    out_.estimates[k].channel = c.channel;
  }
}

const EstimatorOutput& TriplexVoter::step(const MeasurementFrame& frame) {
  out_.t = frame.t;
  for (std::size_t k = 0; k < channels_.size(); ++k)
    vote(channels_[k], frame, &out_.sensors[k * kAdiruCount], out_.estimates[k]);
  return out_;
}

void TriplexVoter::vote(ChannelVote& c, const MeasurementFrame& frame, SensorStatus* status,
                        ChannelEstimate& estimate) {
  std::array<double, kAdiruCount> x{};
  SensorMask valid{}, admitted{};
  for (int i = 0; i < kAdiruCount; ++i) {
    x[i] = frame(c.channel, i);
    valid[i] = frame.valid(c.channel, i) && std::isfinite(x[i]);
    if (!valid[i]) ++out_.skipped_measurements;
    admitted[i] = valid[i] && !c.monitor[i].faulty();
  }
  // Each sensor is compared with the median of the sensors admitted before this frame. With every
  // sensor excluded, with the median of the valid ones: the channel is lost, but a sensor that
  // agrees again may still be re-admitted.
  const int n_admitted = count(admitted);
  const SensorMask& reference_set = n_admitted > 0 ? admitted : valid;
  const int n_reference = count(reference_set);
  const double reference = median_of_admitted(x, reference_set);
  const double scale_variance = c.scale_sigma * c.scale_sigma * reference * reference;
  const double sensor_variance = c.sensor_variance + scale_variance;
  for (int i = 0; i < kAdiruCount; ++i) {
    SensorStatus& s = status[i];
    // A sensor that is its own reference (the last one admitted) is compared with nothing.
    if (valid[i] && !(reference_set[i] && n_reference == 1)) {
      s.innovation = x[i] - reference;
      s.score = std::abs(s.innovation) * c.inverse_threshold;
      s.innovation_variance = sensor_variance > 0.0
                                  ? deviation_variance_factor(n_reference, reference_set[i]) * sensor_variance
                                  : kNaN;
    } else {
      s.innovation = kNaN;
      s.score = kNaN;
      s.innovation_variance = kNaN;
    }
    s.fault = c.monitor[i].update(frame.t, s.score);
    s.t_first_fault = c.monitor[i].t_first_fault();
    // A sensor flagged at this frame is already out of this frame's value.
    admitted[i] = valid[i] && !s.fault;
    s.used = admitted[i];
  }
  const int n_used = count(admitted);
  estimate.publish(median_of_admitted(x, admitted),
                   sensor_variance > 0.0 ? median_variance_factor(n_used) * sensor_variance : kNaN);
  estimate.virtual_sensor = false;
}

}  // namespace fdi
