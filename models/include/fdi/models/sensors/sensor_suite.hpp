#pragma once
// The sensors of one run: IRU, three ADIRUs, GPS and engine pseudo-sensors, each signal a staged
// pipeline (channel_pipeline.hpp) sampled at its own rate and held at the base rate. One instance
// per run, seeded; step() is causal and allocation-free.
//
// Seeds (docs/sensors.md): a run has one seed; the sensors' streams hang from
// derive_seed(run_seed, "sensors") (each signal from derive_seed(that, signal_name), the IRU's
// misalignment from derive_seed(that, "iru.misalignment")), the faults' from
// derive_seed(run_seed, "faults"). Changing the fault case leaves every sensor draw unchanged, so
// a faulty run and its fault-free twin differ only by the fault.
#include <array>
#include <cstdint>

#include "fdi/models/faults/fault_injector.hpp"
#include "fdi/models/linear_algebra.hpp"
#include "fdi/models/sensors/channel_pipeline.hpp"
#include "fdi/models/sensors/sample_clock.hpp"
#include "fdi/models/sensors/sensor_geometry.hpp"
#include "fdi/models/sensors/sensor_suite_spec.hpp"
#include "fdi/models/truth_sample.hpp"

namespace fdi {

// The seeds of a run's sensor and fault streams.
std::uint64_t sensor_seed(std::uint64_t run_seed);
std::uint64_t fault_seed(std::uint64_t run_seed);

class SensorSuite {
 public:
  // `geometry` is the run's own (dispersed CG). Throws std::invalid_argument when the spec is
  // invalid or a channel's rate exceeds the base rate.
  SensorSuite(const SensorSuiteSpec& spec, const SensorGeometry& geometry, double base_rate_hz,
              std::uint64_t run_seed, const FaultCase& faults = {});

  // The frame of the next base-rate tick (truth samples in time order).
  const MeasurementFrame& step(const TruthSample& truth);

  const MeasurementFrame& frame() const { return frame_; }
  const Mat3& iru_misalignment() const { return c_case_body_; }
  const ChannelPipeline& pipeline(int signal) const { return pipeline_[signal]; }
  // What the suite was built from (campaign dispersions are read back from it in their tests).
  const SensorSuiteSpec& spec() const { return spec_; }
  const FaultInjector& faults() const { return faults_; }

 private:
  // Runs signal `s`'s pipeline on a new sample.
  void sample(int s, double ideal, double dt);
  void step_iru(const TruthSample& truth);
  void step_adiru(int unit, const TruthSample& truth);
  void step_gps_and_engine(const TruthSample& truth);

  SensorSuiteSpec spec_;
  SensorGeometry geometry_;
  FaultInjector faults_;
  std::array<bool, kSignalCount> faulted_{};
  std::array<ChannelPipeline, kSignalCount> pipeline_;
  std::array<SampleClock, kChannelCount> clock_;  // the three units of a channel sample together
  std::array<bool, kChannelCount> due_{};          // this tick's new samples, per channel
  Mat3 c_case_body_ = Mat3::Identity();
  bool misaligned_ = false;
  double t_ = 0.0;
  MeasurementFrame frame_;
};

}  // namespace fdi
