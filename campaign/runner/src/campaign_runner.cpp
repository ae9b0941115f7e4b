#include "fdi/runner/campaign_runner.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <time.h>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdi/analysis/run_scorer.hpp"
#include "fdi/config/parameters.hpp"
#include "fdi/recorded/estimate_csv.hpp"
#include "fdi/runner/estimator_bank.hpp"
#include "fdi/runner/flight_sample_build.hpp"
#include "fdi/runner/flight_truth.hpp"
#include "fdi/runner/progress.hpp"
#include "fdi/store/score_json.hpp"

namespace fdi {
namespace {

// CPU time of the calling thread: a run's own cost, whatever the other threads do.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string parameters_json(const ParameterSet& values) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& v : values) j[v.name] = v.value;
  return j.dump();
}

FaultTruth fault_truth(const FaultCase& fc) {
  FaultTruth t;
  for (const FaultSpec& f : fc.faults) t.add(f.channel, f.sensors, f.onset_s);
  t.max_detection_time_s = fc.max_detection_time_s;
  return t;
}

// The truth of every channel an estimator may consolidate, for its estimation error.
ChannelValues channel_truth(const TruthSample& s) {
  ChannelValues v;
  v.fill(kNaN);
  v[static_cast<int>(Channel::alpha)] = s.alpha;
  v[static_cast<int>(Channel::beta)] = s.beta;
  v[static_cast<int>(Channel::vtas)] = s.tas_mps;
  v[static_cast<int>(Channel::ps)] = s.p_static_Pa;
  v[static_cast<int>(Channel::pt)] = s.p_total_Pa;
  v[static_cast<int>(Channel::tt)] = s.T_total_K;
  v[static_cast<int>(Channel::cas)] = s.cas_mps;
  v[static_cast<int>(Channel::mach)] = s.mach;
  v[static_cast<int>(Channel::phi)] = s.phi;
  v[static_cast<int>(Channel::theta)] = s.theta;
  v[static_cast<int>(Channel::psi)] = s.psi;
  return v;
}

// The channels of a stored time history: the kinematic ones (Van Eykeren & Chu's plots), the consolidated
// air data (Alcalay et al.'s CAS and Mach) and the probes they come from (Ps, Pt, Tt), each with its
// truth and its three sensors.
struct HistoryChannel {
  Channel channel;
  const char* truth_column;
  double TruthSample::*truth;
};
constexpr std::array<HistoryChannel, 8> kHistoryChannels = {{{Channel::vtas, "truth_V_tas", &TruthSample::tas_mps},
                                                             {Channel::alpha, "truth_alpha", &TruthSample::alpha},
                                                             {Channel::beta, "truth_beta", &TruthSample::beta},
                                                             {Channel::cas, "truth_cas", &TruthSample::cas_mps},
                                                             {Channel::mach, "truth_mach", &TruthSample::mach},
                                                             {Channel::ps, "truth_ps", &TruthSample::p_static_Pa},
                                                             {Channel::pt, "truth_pt", &TruthSample::p_total_Pa},
                                                             {Channel::tt, "truth_tt", &TruthSample::T_total_K}}};

// The leading columns of a stored time history: the truths, then the three sensors of each
// channel, before the estimators' columns (EstimateCsvWriter, every air-data channel).
const std::vector<std::string>& history_columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v;
    for (const HistoryChannel& h : kHistoryChannels) v.push_back(h.truth_column);
    for (const HistoryChannel& h : kHistoryChannels)
      for (int i = 0; i < kAdiruCount; ++i) v.push_back(std::string(signal_name(signal_index(h.channel, i))));
    return v;
  }();
  return c;
}

// One fault case flown on the sample: its frames (its own sensor suite, on the same streams as
// the other cases: common random numbers; or the recorded frames with its faults), its own
// estimators and scorers.
struct Lane {
  RunFrames* frames = nullptr;
  EstimatorBank estimators;  // the first frame resets them
  std::vector<RunScorer> scorers;
  std::unique_ptr<std::ostringstream> history;
  std::unique_ptr<EstimateCsvWriter> writer;
  std::vector<double> leading;
  std::string error;  // non-empty: this run failed
};

// Recorded frames have no truth: the scores keep the flags, the estimation errors stay empty.
ChannelValues no_truth() {
  ChannelValues v;
  v.fill(kNaN);
  return v;
}

void step_lane(Lane& lane, const MeasurementFrame& frame, const TruthSample* truth, const ChannelValues& cv) {
  if (!lane.estimators.feed(frame)) return;
  const std::vector<const EstimatorOutput*>& outputs = lane.estimators.outputs();
  for (std::size_t i = 0; i < outputs.size(); ++i) lane.scorers[i].step(*outputs[i], cv);
  if (lane.writer) {
    std::size_t j = 0;
    for (const HistoryChannel& h : kHistoryChannels) lane.leading[j++] = truth ? truth->*h.truth : kNaN;
    for (const HistoryChannel& h : kHistoryChannels)
      for (int i = 0; i < kAdiruCount; ++i) lane.leading[j++] = frame(h.channel, i);
    lane.writer->write(frame.t, outputs, lane.leading);
  }
}

}  // namespace

std::vector<StoredRun> run_flight_sample(const LoadedCampaign& c, const RunTable& table, int sample_index,
                                         const std::vector<int>& runs,
                                         const std::function<bool(const RunEntry&)>& keep_history) {
  const double cpu0 = cpu_seconds();
  const FlightSample s = table.samples[static_cast<std::size_t>(sample_index)];
  std::vector<StoredRun> out;
  for (int r : runs) {
    const RunEntry& e = table.runs[r];
    StoredRun rec;
    rec.run_key = table.run_key(e);
    rec.flight = c.spec.flights[s.flight].name;
    rec.sample = s.key.substr(s.key.find('/') + 1);
    rec.fault_case = c.spec.fault_cases[e.fault_case].name;
    rec.parameters_json = parameters_json(s.values);
    rec.seed = s.seed;
    out.push_back(std::move(rec));
  }
  auto fail_all = [&](const std::string& why) {
    for (auto& r : out) {
      r.ok = false;
      r.error = why;
      r.estimators.clear();
      r.history_csv.clear();
    }
  };
  std::vector<std::string> names;
  for (const auto& e : c.estimators) names.push_back(e.name);
  try {
    FlightSampleBuild built = build_flight_sample(c, table, sample_index, runs);
    const bool recorded = has_recorded_measurements(built.inputs.flight);
    // The estimators know the nominal aircraft's geometry and sensors, not the run's dispersed
    // ones, and the run's gross weight (estimator_knowledge.hpp).
    const EstimatorKnowledge known = built.estimator_knowledge();
    std::vector<Lane> lanes(runs.size());
    for (std::size_t k = 0; k < runs.size(); ++k) {
      Lane& lane = lanes[k];
      lane.frames = &built.runs[k];
      lane.error = lane.frames->error;
      if (!lane.error.empty()) continue;
      try {
        const FaultTruth truth = fault_truth(built.inputs.fault_cases[k]);
        lane.estimators = EstimatorBank(c.estimators, known.context());
        for (std::size_t i = 0; i < lane.estimators.size(); ++i) {
          RunScorerParams p;
          p.confirm_samples = lane.estimators.estimator(i).confirm_samples();
          lane.scorers.emplace_back(truth, p);
        }
        if (keep_history && keep_history(table.runs[runs[k]])) {
          lane.history = std::make_unique<std::ostringstream>();
          lane.writer = std::make_unique<EstimateCsvWriter>(*lane.history, names, history_columns(), true);
          lane.leading.assign(history_columns().size(), kNaN);
        }
      } catch (const std::exception& ex) {
        lane.error = ex.what();
      }
    }
    // Every lane in lockstep on the one truth stream (or the recorded rows): nothing per step kept.
    std::optional<SimError> err;
    if (recorded) {
      const ChannelValues cv = no_truth();
      for (bool more = true; more;) {
        more = false;
        for (Lane& lane : lanes) {
          if (!lane.error.empty()) continue;
          if (const MeasurementFrame* frame = lane.frames->next(nullptr)) {
            step_lane(lane, *frame, nullptr, cv);
            more = true;
          }
        }
      }
    } else {
      err = run_flight(built.flight, [&](const TruthSample& truth) {
        const ChannelValues cv = channel_truth(truth);
        for (Lane& lane : lanes)
          if (lane.error.empty()) step_lane(lane, *lane.frames->next(&truth), &truth, cv);
        return true;
      });
    }
    if (err) {
      fail_all(fmt::format("simulation failed at t = {:.4f} s: {}", err->t, err->reason));
    } else {
      for (std::size_t k = 0; k < lanes.size(); ++k) {
        StoredRun& rec = out[k];
        Lane& lane = lanes[k];
        if (!lane.error.empty()) {
          rec.ok = false;
          rec.error = lane.error;
          continue;
        }
        for (std::size_t i = 0; i < lane.estimators.size(); ++i) {
          const RunScore score = lane.scorers[i].finish();
          StoredScore st;
          st.estimator = names[i];
          st.detected = score.outcome.detected;
          st.missed = score.outcome.missed;
          st.late = score.outcome.late;
          st.false_alarm = score.outcome.false_alarm;
          st.isolation_ok = score.outcome.isolation_correct;
          st.dtp = score.outcome.dtp;
          st.score_json = score_to_json(score);
          rec.estimators.push_back(std::move(st));
        }
        if (lane.history) rec.history_csv = lane.history->str();
      }
    }
  } catch (const std::exception& ex) {
    fail_all(ex.what());
  }
  const double cpu = (cpu_seconds() - cpu0) / static_cast<double>(std::max<std::size_t>(1, out.size()));
  for (auto& r : out) r.cpu_s = cpu;
  return out;
}

CampaignSummary run_campaign(const LoadedCampaign& c, const RunTable& table, ResultsStore& store,
                             const RunnerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CampaignSummary summary;
  summary.runs = table.runs.size();
  // The runs still to do: a bit per run. The runs of sample i are runs[first[i] .. first[i + 1])
  // (the table keeps them together), so a sample's pending runs are read off its range.
  const std::vector<bool> done = store.stored_runs(table.runs.size(), [&](std::size_t r) { return table.run_key(r); });
  std::vector<std::uint32_t> first(table.samples.size() + 1, 0);
  for (std::size_t r = 0; r < table.runs.size(); ++r) {
    if (r > 0 && table.runs[r].sample < table.runs[r - 1].sample)
      throw std::invalid_argument("run_campaign: the table's runs are not grouped by sample");
    if (done[r]) ++summary.stored_before;
    ++first[static_cast<std::size_t>(table.runs[r].sample) + 1];
  }
  for (std::size_t i = 0; i < table.samples.size(); ++i) first[i + 1] += first[i];

  // Time histories: the first `histories_per_case` runs of each fault case in the order of the
  // whole campaign's table (not this shard's, so that shards keep the same ones), and the listed
  // ones.
  const std::vector<std::string> listed = history_run_keys(c.spec);
  const std::set<std::string> history_keys(listed.begin(), listed.end());
  const auto keep_history = [&](const RunEntry& r) { return history_keys.count(table.run_key(r)) > 0; };

  std::mutex mutex;  // the batch, the store, the progress
  std::vector<StoredRun> batch;
  std::unique_ptr<Progress> progress;
  if (options.progress)
    progress = std::make_unique<Progress>(*options.progress, summary.runs, summary.stored_before, options.terminal,
                                          options.progress_interval_s);
  auto commit = [&]() {
    store.append(batch);
    batch.clear();
  };
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, table.samples.size(), 1), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        if (options.stop && options.stop->load()) return;
        std::vector<int> runs;
        for (std::uint32_t r = first[i]; r < first[i + 1]; ++r)
          if (!done[r]) runs.push_back(static_cast<int>(r));
        if (runs.empty()) continue;
        std::vector<StoredRun> records = run_flight_sample(c, table, static_cast<int>(i), runs, keep_history);
        const std::lock_guard<std::mutex> lock(mutex);
        for (auto& r : records) {
          ++summary.ran;
          if (!r.ok) ++summary.failed;
          batch.push_back(std::move(r));
        }
        if (batch.size() >= options.batch_runs) commit();
        if (progress) progress->update(summary.stored_before + summary.ran, summary.failed);
      }
    });
  });
  commit();
  summary.interrupted = options.stop && options.stop->load() && summary.stored_before + summary.ran < summary.runs;
  if (progress) progress->finish(summary.stored_before + summary.ran, summary.failed);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace fdi
