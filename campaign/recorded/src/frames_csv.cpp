#include "fdi/recorded/frames_csv.hpp"

#include <fmt/format.h>

#include <iterator>

namespace fdi {

std::vector<std::string> FramesCsvWriter::columns() {
  std::vector<std::string> c = {"t"};
  for (int s = 0; s < kSignalCount; ++s) c.emplace_back(signal_name(s));
  for (int s = 0; s < kSignalCount; ++s) c.push_back(fmt::format("valid_{}", signal_name(s)));
  for (int s = 0; s < kSignalCount; ++s) c.push_back(fmt::format("fresh_{}", signal_name(s)));
  c.emplace_back("configuration");
  return c;
}

FramesCsvWriter::FramesCsvWriter(std::ostream& out) : out_(out) {
  const auto cols = columns();
  std::string h;
  for (size_t i = 0; i < cols.size(); ++i) h += (i ? "," : "") + cols[i];
  out_ << h << '\n';
}

void FramesCsvWriter::write(const MeasurementFrame& f) {
  line_.clear();
  fmt::format_to(std::back_inserter(line_), "{}", f.t);  // shortest round-trip form
  for (double v : f.value) fmt::format_to(std::back_inserter(line_), ",{}", v);
  for (std::uint8_t flags : f.flags) line_ += (flags & kValid) ? ",1" : ",0";
  for (std::uint8_t flags : f.flags) line_ += (flags & kFresh) ? ",1" : ",0";
  fmt::format_to(std::back_inserter(line_), ",{}", f.configuration);
  line_ += '\n';
  out_ << line_;
}

}  // namespace fdi
