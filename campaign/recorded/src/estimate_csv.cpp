#include "fdi/recorded/estimate_csv.hpp"

#include "fdi/analysis/csv_field.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string_view>

namespace fdi {
namespace {

struct CsvChannel {
  Channel channel;
  std::string_view column;  // C in the NAME.C_hat columns (docs/estimators.md, "fdibench estimate")
};
constexpr std::array<CsvChannel, 8> kChannels = {
    {{Channel::vtas, "V_tas"}, {Channel::alpha, "alpha"}, {Channel::beta, "beta"}, {Channel::cas, "cas"},
     {Channel::mach, "mach"}, {Channel::ps, "ps"}, {Channel::pt, "pt"}, {Channel::tt, "tt"}}};
// The first three always; all of them with air_data_channels.
constexpr std::size_t channel_count(bool air_data_channels) { return air_data_channels ? kChannels.size() : 3; }

}  // namespace

std::vector<std::string> EstimateCsvWriter::columns(const std::vector<std::string>& names,
                                                   const std::vector<std::string>& leading,
                                                   bool air_data_channels) {
  std::vector<std::string> c{"t"};
  c.insert(c.end(), leading.begin(), leading.end());
  for (const std::string& n : names)
    for (std::size_t k = 0; k < channel_count(air_data_channels); ++k) {
      const CsvChannel& ch = kChannels[k];
      c.push_back(fmt::format("{}.{}_hat", n, ch.column));
      for (int i = 1; i <= kAdiruCount; ++i) c.push_back(fmt::format("{}.score_{}_{}", n, ch.column, i));
      for (int i = 1; i <= kAdiruCount; ++i) c.push_back(fmt::format("{}.flag_{}_{}", n, ch.column, i));
    }
  return c;
}

EstimateCsvWriter::EstimateCsvWriter(std::ostream& out, std::vector<std::string> names,
                                     std::vector<std::string> leading, bool air_data_channels)
    : out_(out), estimators_(names.size()), leading_(leading.size()), air_data_channels_(air_data_channels) {
  const auto cols = columns(names, leading, air_data_channels);
  for (std::size_t i = 0; i < cols.size(); ++i) out_ << (i ? "," : "") << csv_field(cols[i]);
  out_ << '\n';
}

void EstimateCsvWriter::write(double t, const std::vector<const EstimatorOutput*>& outputs,
                              const std::vector<double>& leading) {
  if (outputs.size() != estimators_ || leading.size() != leading_)
    throw std::invalid_argument(fmt::format("EstimateCsvWriter: {} outputs and {} leading values for {} estimators and {} columns",
                                            outputs.size(), leading.size(), estimators_, leading_));
  line_.clear();
  auto out = std::back_inserter(line_);
  fmt::format_to(out, "{}", t);
  for (double v : leading) fmt::format_to(out, ",{}", v);
  for (const EstimatorOutput* o : outputs) {
    for (std::size_t k = 0; k < channel_count(air_data_channels_); ++k) {
      const CsvChannel& ch = kChannels[k];
      const ChannelEstimate* e = o->estimate(ch.channel);
      fmt::format_to(out, ",{}", e && e->valid ? e->value : kNaN);
      const SensorStatus* s[kAdiruCount];
      for (int i = 0; i < kAdiruCount; ++i) s[i] = o->status(signal_index(ch.channel, i));
      for (int i = 0; i < kAdiruCount; ++i) fmt::format_to(out, ",{}", s[i] ? s[i]->score : kNaN);
      for (int i = 0; i < kAdiruCount; ++i) fmt::format_to(out, ",{}", s[i] && s[i]->fault ? 1 : 0);
    }
  }
  line_ += '\n';
  out_ << line_;
}

}  // namespace fdi
