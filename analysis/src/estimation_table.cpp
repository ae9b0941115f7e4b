#include "fdi/analysis/estimation_table.hpp"
#include "json_text.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdi/analysis/aggregate.hpp"
#include "fdi/analysis/table_numbers.hpp"
#include "fdi/models/constants.hpp"
#include "fdi/models/validation.hpp"

namespace fdi {
namespace {

// A Mach on a bin edge (0.25 / 0.05 = 4.999...) belongs to the bin above it.
constexpr double kBinSlack = 1e-9;

long mach_bin(double mach, double width) {
  return std::isfinite(mach) ? static_cast<long>(std::floor(mach / width + kBinSlack)) : -1;
}

const ErrorStats* after_onset(const EstimationRecord& r, Channel c) {
  for (const ChannelError& e : r.errors)
    if (e.channel == c) return &e.after_onset;
  return nullptr;
}

void take(ChannelMax& m, const EstimationRecord& r, Channel c) {
  const ErrorStats* e = after_onset(r, c);
  if (!e || !(e->max_abs >= 0.0)) return;  // NaN: the channel had no scored step
  if (std::isnan(m.max_abs) || e->max_abs > m.max_abs) m = {e->max_abs, r.fault_case};
}

nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json text_or_null(const ChannelMax& m) {
  return std::isnan(m.max_abs) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.fault_case);
}

std::string bin_text(const EstimationRow& r) {
  return std::isnan(r.mach_low) ? "its own" : fmt::format("{:.2f}-{:.2f}", r.mach_low, r.mach_high);
}

}  // namespace

bool EstimationTableParams::is_valid(std::string* why) const {
  if (!(lambda_cas_mps > 0.0 && std::isfinite(lambda_cas_mps))) return invalid(why, "lambda_CAS must be positive");
  if (!(lambda_alpha_rad > 0.0 && std::isfinite(lambda_alpha_rad)))
    return invalid(why, "lambda_alpha must be positive");
  if (!(mach_bin_width > 0.0 && mach_bin_width <= 1.0)) return invalid(why, "the Mach bin width must lie in (0, 1]");
  return true;
}

std::vector<EstimationRow> estimation_table(std::span<const EstimationRecord> records,
                                            const EstimationTableParams& p) {
  std::vector<std::string> flights, cases, estimators;  // in order of first appearance
  auto order = [](std::vector<std::string>& v, const std::string& s) {
    const auto it = std::find(v.begin(), v.end(), s);
    if (it != v.end()) return static_cast<long>(it - v.begin());
    v.push_back(s);
    return static_cast<long>(v.size() - 1);
  };
  struct Keyed {
    long flight, bin, fault_case, estimator;
    EstimationRow row;
  };
  std::vector<Keyed> rows;
  for (const EstimationRecord& r : records) {
    if (is_fault_free_case(r.fault_case)) continue;
    const long f = order(flights, r.flight), e = order(estimators, r.estimator), b = mach_bin(r.mach, p.mach_bin_width);
    const long c = p.by_fault_case ? order(cases, r.fault_case) : 0;
    auto it = std::find_if(rows.begin(), rows.end(), [&](const Keyed& k) {
      return k.flight == f && k.bin == b && k.fault_case == c && k.estimator == e;
    });
    if (it == rows.end()) {
      EstimationRow row;
      row.flight = r.flight;
      row.estimator = r.estimator;
      if (p.by_fault_case) row.fault_case = r.fault_case;
      if (b >= 0) {
        row.mach_low = b * p.mach_bin_width;
        row.mach_high = (b + 1) * p.mach_bin_width;
      }
      rows.push_back({f, b, c, e, row});
      it = rows.end() - 1;
    }
    EstimationRow& row = it->row;
    if (r.failed) {
      ++row.failed;
      continue;
    }
    ++row.runs;
    take(row.cas, r, Channel::cas);
    take(row.alpha, r, Channel::alpha);
    take(row.vtas, r, Channel::vtas);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Keyed& a, const Keyed& b) {
    if (a.flight != b.flight) return a.flight < b.flight;
    if (a.bin != b.bin) return a.bin < b.bin;
    if (a.fault_case != b.fault_case) return a.fault_case < b.fault_case;
    return a.estimator < b.estimator;
  });
  std::vector<EstimationRow> out;
  out.reserve(rows.size());
  for (Keyed& k : rows) {
    k.row.cas_normalised = k.row.cas.max_abs / p.lambda_cas_mps;
    k.row.alpha_normalised = k.row.alpha.max_abs / p.lambda_alpha_rad;
    out.push_back(std::move(k.row));
  }
  return out;
}

std::string estimation_table_markdown(std::span<const EstimationRow> rows, const EstimationTableParams& p) {
  std::string s = fmt::format(
      "Largest estimation errors after the fault onset, over the fault runs of each row; lambda_CAS = "
      "{} kt, lambda_alpha = {} deg.\n\n",
      format_significant(p.lambda_cas_mps / kKtToMps, 3, "-"), format_significant(p.lambda_alpha_rad * kRadToDeg, 3, "-"));
  const std::string case_head = p.by_fault_case ? " Fault case |" : "", case_rule = p.by_fault_case ? "---|" : "";
  s += "| Flight | Mach |" + case_head +
       " Estimator | Runs | Failed | max \\|dCAS\\| (kt) | / lambda_CAS | max \\|dalpha\\| (deg) "
       "| / lambda_alpha | max \\|dV_TAS\\| (kt) | worst case (CAS) | worst case (alpha) |\n";
  s += "|---|---|" + case_rule + "---|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
  constexpr std::string_view kNone = "—";
  for (const EstimationRow& r : rows)
    s += fmt::format("| {} | {} |{} {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.flight, bin_text(r),
                     p.by_fault_case ? " " + r.fault_case + " |" : "", r.estimator,
                     r.runs, r.failed, format_fixed(r.cas.max_abs / kKtToMps, 2, kNone),
                     format_fixed(r.cas_normalised, 2, kNone), format_fixed(r.alpha.max_abs * kRadToDeg, 2, kNone),
                     format_fixed(r.alpha_normalised, 2, kNone), format_fixed(r.vtas.max_abs / kKtToMps, 2, kNone),
                     std::isnan(r.cas.max_abs) ? std::string(kNone) : r.cas.fault_case,
                     std::isnan(r.alpha.max_abs) ? std::string(kNone) : r.alpha.fault_case);
  return s;
}

std::string estimation_table_json(std::span<const EstimationRow> rows, const EstimationTableParams& p) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const EstimationRow& r : rows)
    list.push_back({
        {"flight", r.flight},
        {"mach_low", number_or_null(r.mach_low)},
        {"mach_high", number_or_null(r.mach_high)},
        {"fault_case", p.by_fault_case ? nlohmann::ordered_json(r.fault_case) : nlohmann::ordered_json(nullptr)},
        {"estimator", r.estimator},
        {"runs", r.runs},
        {"failed", r.failed},
        {"max_cas_error_kt", number_or_null(r.cas.max_abs / kKtToMps)},
        {"cas_normalised", number_or_null(r.cas_normalised)},
        {"max_alpha_error_deg", number_or_null(r.alpha.max_abs * kRadToDeg)},
        {"alpha_normalised", number_or_null(r.alpha_normalised)},
        {"max_vtas_error_kt", number_or_null(r.vtas.max_abs / kKtToMps)},
        {"cas_worst_case", text_or_null(r.cas)},
        {"alpha_worst_case", text_or_null(r.alpha)},
    });
  const nlohmann::ordered_json j = {{"lambda_cas_kt", p.lambda_cas_mps / kKtToMps},
                                    {"lambda_alpha_deg", p.lambda_alpha_rad * kRadToDeg},
                                    {"mach_bin_width", p.mach_bin_width},
                                    {"rows", list}};
  return json_text(j);
}

}  // namespace fdi
