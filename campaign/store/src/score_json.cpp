#include "fdi/store/score_json.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace fdi {
namespace {

using json = nlohmann::json;

json num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}
double num(const json& j) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    throw std::invalid_argument("stored score: '" + s + "' is not a number");
  }
  return j.get<double>();
}

// An index the readers use to address a table (a signal, a channel): one outside [0, count) would
// read past it (found by tests/fuzz/fuzz_results_db.cpp: a stored signal 65).
int index_in(const json& j, int count, const char* what) {
  const int i = j.get<int>();
  if (i < 0 || i >= count)
    throw std::invalid_argument("stored score: " + std::string(what) + " " + std::to_string(i) + " is not one (0 to " +
                                std::to_string(count - 1) + ")");
  return i;
}

// A set of signals, one bit each: a bit past the last signal names none.
SignalMask signal_set(const json& j, const char* what) {
  const SignalMask m = j.get<SignalMask>();
  if (kSignalCount < 64 && (m >> kSignalCount) != 0)
    throw std::invalid_argument("stored score: " + std::string(what) + " names a signal past the last one");
  return m;
}

json records(const std::vector<RecordPoint>& r) {
  json a = json::array();
  for (const auto& p : r) a.push_back(json::array({num(p.t), num(p.score)}));
  return a;
}
std::vector<RecordPoint> records(const json& a) {
  std::vector<RecordPoint> r;
  for (const auto& p : a) r.push_back({num(p.at(0)), num(p.at(1))});
  return r;
}

json errors(const ErrorStats& e) { return {{"samples", e.samples}, {"rms", num(e.rms)}, {"max_abs", num(e.max_abs)}}; }
ErrorStats errors(const json& j) { return {j.at("samples").get<long>(), num(j.at("rms")), num(j.at("max_abs"))}; }

}  // namespace

std::string score_to_json(const RunScore& s) {
  const RunOutcome& o = s.outcome;
  json j;
  j["outcome"] = {{"fault_free", o.fault_free},
                  {"detected", o.detected},
                  {"t_detect_s", num(o.t_detect_s)},
                  {"dtp", num(o.dtp)},
                  {"missed", o.missed},
                  {"late", o.late},
                  {"false_alarm", o.false_alarm},
                  {"t_false_alarm_s", num(o.t_false_alarm_s)},
                  {"false_alarm_sensors", o.false_alarm_sensors},
                  {"isolated_signals", o.isolated_signals},
                  {"isolation_correct", o.isolation_correct},
                  {"exact", o.exact},
                  {"model_failure", o.model_failure},
                  {"t_model_failure_s", num(o.t_model_failure_s)}};
  j["t_start_s"] = num(s.t_start_s);
  j["t_end_s"] = num(s.t_end_s);
  j["steps"] = s.steps;
  j["faulty_signals"] = s.faulty_signals;
  j["t_onset_s"] = num(s.t_onset_s);
  j["t_max_s"] = num(s.t_max_s);
  j["isolation_deadline_s"] = num(s.isolation_deadline_s);
  j["confirm_samples"] = s.confirm_samples;
  json est = json::array();
  for (const auto& e : s.estimation)
    est.push_back({{"channel", static_cast<int>(e.channel)}, {"whole_run", errors(e.whole_run)}, {"after_onset", errors(e.after_onset)}});
  j["estimation"] = est;
  json sensors = json::array();
  for (const auto& t : s.sensors)
    sensors.push_back({{"signal", t.signal},
                       {"onset_s", num(t.onset_s)},
                       {"max_healthy_score", num(t.max_healthy_score)},
                       {"max_healthy_score_to_deadline", num(t.max_healthy_score_to_deadline)},
                       {"healthy_records", records(t.healthy_records)},
                       {"healthy_records_complete_until_s", num(t.healthy_records_complete_until_s)},
                       {"t_first_after_onset_s", num(t.t_first_after_onset_s)},
                       {"max_score_after_onset", num(t.max_score_after_onset)},
                       {"max_score_after_onset_to_deadline", num(t.max_score_after_onset_to_deadline)},
                       {"fault_records", records(t.fault_records)},
                       {"fault_records_complete_until_s", num(t.fault_records_complete_until_s)},
                       {"t_first_flag_s", num(t.t_first_flag_s)}});
  j["sensors"] = sensors;
  j["untracked_statuses"] = s.untracked_statuses;
  return j.dump();
}

RunScore score_from_json(const std::string& text) {
  RunScore s;
  try {
    const json j = json::parse(text);
    const json& o = j.at("outcome");
    s.outcome.fault_free = o.at("fault_free").get<bool>();
    s.outcome.detected = o.at("detected").get<bool>();
    s.outcome.t_detect_s = num(o.at("t_detect_s"));
    s.outcome.dtp = num(o.at("dtp"));
    s.outcome.missed = o.at("missed").get<bool>();
    s.outcome.late = o.at("late").get<bool>();
    s.outcome.false_alarm = o.at("false_alarm").get<bool>();
    s.outcome.t_false_alarm_s = num(o.at("t_false_alarm_s"));
    s.outcome.false_alarm_sensors = o.at("false_alarm_sensors").get<int>();
    s.outcome.isolated_signals = signal_set(o.at("isolated_signals"), "isolated_signals");
    s.outcome.isolation_correct = o.at("isolation_correct").get<bool>();
    s.outcome.exact = o.at("exact").get<bool>();
    // Written since the model failure became an outcome; an older database does not know.
    s.outcome.model_failure_recorded = o.contains("model_failure");
    if (s.outcome.model_failure_recorded) {
      s.outcome.model_failure = o.at("model_failure").get<bool>();
      s.outcome.t_model_failure_s = num(o.at("t_model_failure_s"));
    }
    s.t_start_s = num(j.at("t_start_s"));
    s.t_end_s = num(j.at("t_end_s"));
    s.steps = j.at("steps").get<long>();
    s.faulty_signals = signal_set(j.at("faulty_signals"), "faulty_signals");
    s.t_onset_s = num(j.at("t_onset_s"));
    s.t_max_s = num(j.at("t_max_s"));
    s.isolation_deadline_s = num(j.at("isolation_deadline_s"));
    s.confirm_samples = j.at("confirm_samples").get<int>();
    for (const auto& e : j.at("estimation"))
      s.estimation.push_back({static_cast<Channel>(index_in(e.at("channel"), kChannelCount, "channel")),
                              errors(e.at("whole_run")), errors(e.at("after_onset"))});
    for (const auto& t : j.at("sensors")) {
      SensorScoreTrace tr;
      tr.signal = index_in(t.at("signal"), kSignalCount, "signal");
      tr.onset_s = num(t.at("onset_s"));
      tr.max_healthy_score = num(t.at("max_healthy_score"));
      tr.max_healthy_score_to_deadline = num(t.at("max_healthy_score_to_deadline"));
      tr.healthy_records = records(t.at("healthy_records"));
      tr.healthy_records_complete_until_s = num(t.at("healthy_records_complete_until_s"));
      tr.t_first_after_onset_s = num(t.at("t_first_after_onset_s"));
      tr.max_score_after_onset = num(t.at("max_score_after_onset"));
      tr.max_score_after_onset_to_deadline = num(t.at("max_score_after_onset_to_deadline"));
      tr.fault_records = records(t.at("fault_records"));
      tr.fault_records_complete_until_s = num(t.at("fault_records_complete_until_s"));
      tr.t_first_flag_s = num(t.at("t_first_flag_s"));
      s.sensors.push_back(std::move(tr));
    }
    s.untracked_statuses = j.at("untracked_statuses").get<long>();
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("stored score is malformed: ") + e.what());
  }
  return s;
}

RunScore stored_score(const std::string& db, const StoredRun& run, const StoredScore& score) {
  try {
    return score_from_json(score.score_json);
  } catch (const std::invalid_argument& e) {
    throw StoreError(db + ": run " + run.run_key + ", estimator " + score.estimator + ": " + e.what() +
                     ": the database was altered or damaged (rerun the campaign, or restore the file)");
  }
}

}  // namespace fdi
