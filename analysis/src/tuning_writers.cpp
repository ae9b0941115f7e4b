#include "fdi/analysis/tuning_writers.hpp"
#include "json_text.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdi/analysis/csv_field.hpp"
#include "fdi/analysis/table_numbers.hpp"
#include "fdi/analysis/table_writers.hpp"

namespace fdi {
namespace {

constexpr std::string_view kMissing = "—";

std::string number(double x, int digits) {
  return std::isfinite(x) ? format_significant(x, digits, kMissing) : std::string(kMissing);
}
std::string threshold_text(double t) { return fmt::format("{:g}", t); }
std::string sensor_text(int signal) { return signal >= 0 ? std::string(signal_name(signal)) : std::string(kMissing); }

bool is_recommended(const EstimatorTuning& e, std::size_t variant, std::size_t point) {
  return e.recommended && e.recommended->variant == variant && e.recommended->point == point;
}

std::string recommendation_text(const EstimatorTuning& e) {
  // The largest healthy score is over the fault-free runs and before the onsets (tuning.hpp).
  if (!e.recommended) {
    std::string s = "No recommendation: no (variant, T) of the grid has 100 % detection and no false alarm.";
    for (const VariantSweep& v : e.variants)
      s += fmt::format(" {}: no false alarm needs T ≥ {}, no missed run T < {}.", v.variant,
                       number(v.healthy_peak.score, 3), number(v.detection_edge, 3));
    return s + "\n";
  }
  const TuningChoice& c = *e.recommended;
  const VariantSweep& v = e.variants[c.variant];
  const TuningPoint& p = v.points[c.point];
  std::string s = fmt::format(
      "Recommended: {}, T = {} — the smallest DTP mean (over the {} detected fault runs of every case, pooled) "
      "with 100 % detection and no false alarm: DTP mean {}, DTP max {}.",
      v.variant, threshold_text(p.threshold), p.dtp_count, number(p.dtp_mean, 2), number(p.dtp_max, 2));
  const double peak = v.healthy_peak.score;
  if (std::isfinite(peak)) {
    s += fmt::format(" Margin to the nearest false alarm: T − {} = {}", number(peak, 3), number(c.margin, 3));
    if (peak > 0.0) s += fmt::format(" (T / {} = {})", number(peak, 3), number(p.threshold / peak, 3));
    s += fmt::format(", {} being the largest healthy score ({} of {}).", number(peak, 3),
                     sensor_text(v.healthy_peak.signal), v.healthy_peak.run_key);
  }
  return s + "\n";
}

nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::optional<TuningFormat> tuning_format_from_name(std::string_view name) {
  if (name == "md" || name == "markdown") return TuningFormat::markdown;
  if (name == "csv") return TuningFormat::csv;
  if (name == "json") return TuningFormat::json;
  return std::nullopt;
}

std::string tuning_markdown(std::span<const EstimatorTuning> tunings) {
  std::string out;
  for (const EstimatorTuning& e : tunings) {
    if (!out.empty()) out += '\n';
    out += fmt::format(
        "## {}\n\nT is in the units of the estimator's health score. False alarms: runs with a flag in a fault-free run "
        "or before the onset; none at any T at or above a variant's largest healthy score (over the fault-free runs "
        "and before the onsets). Flags on a healthy sensor after the onset are counted apart (the report's False "
        "alarms column counts both). Above a variant's detection edge at least one fault run is missed. The sweep equals a "
        "rerun at T where the scores do not depend on the flags (an estimator that excludes flagged sensors: up to "
        "each run's first flag, for T below the stored one; docs/analysis.md).\n\n"
        "| Variant | Largest healthy score | Sensor | Run | Detection edge |\n|---|---:|---|---|---:|\n",
        e.estimator);
    for (const VariantSweep& v : e.variants)
      out += fmt::format("| {} | {} | {} | {} | {} |\n", v.variant, number(v.healthy_peak.score, 3),
                         sensor_text(v.healthy_peak.signal), v.healthy_peak.run_key.empty() ? kMissing : v.healthy_peak.run_key,
                         number(v.detection_edge, 3));
    out +=
        "\n| Variant | T | Detection (%) | False alarms (%) | DTP mean | DTP max | Missed | Late | False-alarm runs | "
        "Healthy flagged after onset | Runs | Inexact |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < e.variants.size(); ++i) {
      const VariantSweep& v = e.variants[i];
      for (std::size_t j = 0; j < v.points.size(); ++j) {
        const TuningPoint& p = v.points[j];
        const std::string t = threshold_text(p.threshold);
        out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", v.variant,
                           is_recommended(e, i, j) ? "**" + t + "**" : t, format_fixed(p.detection_pct, 1, kMissing),
                           format_fixed(p.false_alarm_pct, 1, kMissing), number(p.dtp_mean, 2), number(p.dtp_max, 2),
                           p.missed, p.late, p.false_alarm_runs, p.flagged_healthy_after_onset, p.runs, p.inexact);
      }
    }
    out += '\n' + recommendation_text(e);
    if (e.recommended) {
      out += fmt::format("\nAt {}, T = {}, per fault case:\n\n", e.variants[e.recommended->variant].variant,
                         threshold_text(e.variants[e.recommended->variant].points[e.recommended->point].threshold));
      out += markdown_table(e.recommended->rows);
    }
  }
  return out;
}

std::string tuning_csv(std::span<const EstimatorTuning> tunings) {
  std::string out =
      "estimator,variant,window,threshold,runs,fault_runs,detected,detection_pct,missed,late,false_alarm_runs,"
      "false_alarm_pct,flagged_healthy_after_onset,dtp_count,dtp_mean,dtp_max,inexact,largest_healthy_score,recommended\n";
  for (const EstimatorTuning& e : tunings)
    for (std::size_t i = 0; i < e.variants.size(); ++i) {
      const VariantSweep& v = e.variants[i];
      for (std::size_t j = 0; j < v.points.size(); ++j) {
        const TuningPoint& p = v.points[j];
        out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(e.estimator),
                           csv_field(v.variant), format_exact(v.window), format_exact(p.threshold), p.runs, p.fault_runs,
                           p.detected, format_exact(p.detection_pct), p.missed, p.late, p.false_alarm_runs,
                           format_exact(p.false_alarm_pct), p.flagged_healthy_after_onset, p.dtp_count, format_exact(p.dtp_mean),
                           format_exact(p.dtp_max), p.inexact,
                           std::isfinite(v.healthy_peak.score) ? format_exact(v.healthy_peak.score) : "",
                           is_recommended(e, i, j) ? 1 : 0);
      }
    }
  return out;
}

std::string tuning_json(std::span<const EstimatorTuning> tunings) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const EstimatorTuning& e : tunings) {
    nlohmann::ordered_json variants = nlohmann::ordered_json::array();
    for (const VariantSweep& v : e.variants) {
      nlohmann::ordered_json points = nlohmann::ordered_json::array();
      for (const TuningPoint& p : v.points)
        points.push_back({{"threshold", p.threshold},
                          {"runs", p.runs},
                          {"fault_runs", p.fault_runs},
                          {"detected", p.detected},
                          {"detection_pct", number_or_null(p.detection_pct)},
                          {"missed", p.missed},
                          {"late", p.late},
                          {"false_alarm_runs", p.false_alarm_runs},
                          {"false_alarm_pct", number_or_null(p.false_alarm_pct)},
                          {"flagged_healthy_after_onset", p.flagged_healthy_after_onset},
                          {"dtp_count", p.dtp_count},
                          {"dtp_mean", number_or_null(p.dtp_mean)},
                          {"dtp_max", number_or_null(p.dtp_max)},
                          {"inexact", p.inexact}});
      variants.push_back(
          {{"variant", v.variant},
           {"window", number_or_null(v.window)},
           {"largest_healthy_score", number_or_null(v.healthy_peak.score)},
           {"largest_healthy_run", v.healthy_peak.run_key.empty() ? nlohmann::ordered_json(nullptr)
                                                                   : nlohmann::ordered_json(v.healthy_peak.run_key)},
           {"largest_healthy_sensor", v.healthy_peak.signal >= 0 ? nlohmann::ordered_json(std::string(signal_name(v.healthy_peak.signal)))
                                                                  : nlohmann::ordered_json(nullptr)},
           {"detection_edge", number_or_null(v.detection_edge)},
           {"points", std::move(points)}});
    }
    nlohmann::ordered_json rec = nullptr;
    if (e.recommended) {
      const VariantSweep& v = e.variants[e.recommended->variant];
      const TuningPoint& p = v.points[e.recommended->point];
      rec = {{"variant", v.variant},
             {"window", number_or_null(v.window)},
             {"threshold", p.threshold},
             {"dtp_mean", number_or_null(p.dtp_mean)},
             {"dtp_max", number_or_null(p.dtp_max)},
             {"margin", number_or_null(e.recommended->margin)},
             {"largest_healthy_score", number_or_null(v.healthy_peak.score)}};
    }
    list.push_back({{"estimator", e.estimator}, {"variants", std::move(variants)}, {"recommended", std::move(rec)}});
  }
  return json_text(list);
}

std::string write_tuning(std::span<const EstimatorTuning> tunings, TuningFormat format) {
  switch (format) {
    case TuningFormat::markdown: return tuning_markdown(tunings);
    case TuningFormat::csv: return tuning_csv(tunings);
    case TuningFormat::json: return tuning_json(tunings);
  }
  return {};
}

}  // namespace fdi
