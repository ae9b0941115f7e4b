#include "fdi/recorded/recorded_measurements.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fdi {

RecordedMeasurements::RecordedMeasurements(std::shared_ptr<const RecordedFlight> flight)
    : flight_(std::move(flight)) {
  if (flight_->kind != RecordedKind::measurements_csv)
    throw std::invalid_argument("RecordedMeasurements: " + flight_->csv_file + " holds a truth, not measurements");
  for (int s = 0; s < kSignalCount; ++s) {
    const int i = flight_->find(std::string(signal_name(s)));
    column_[static_cast<size_t>(s)] = i < 0 ? nullptr : &flight_->columns[static_cast<size_t>(i)];
  }
  // The flaps' position (the frames CSV's last column); a file without it flew the aircraft's
  // first configuration.
  if (const int i = flight_->find("configuration"); i >= 0) configuration_ = &flight_->columns[static_cast<size_t>(i)];
  held_.value.fill(std::numeric_limits<double>::quiet_NaN());
  held_.flags.fill(0);
  last_raw_.fill(std::numeric_limits<double>::quiet_NaN());
}

bool RecordedMeasurements::is_fresh(const RecordedColumn& c, int signal, int row) const {
  switch (c.fresh) {
    case FreshRule::every_row: return true;
    case FreshRule::on_change: {
      const double v = c.value[static_cast<size_t>(row)], last = last_raw_[static_cast<size_t>(signal)];
      // The first sample, and a change of value or of validity (NaN compares unequal to all).
      return !(v == last) && !(std::isnan(v) && std::isnan(last));
    }
    case FreshRule::rate: {
      if (row == 0) return true;
      // A new sample each time t * rate passes a whole number (1e-6 of a period absorbs the
      // rounding of the file's times).
      const auto cycles = [&](int k) { return std::floor(flight_->t_s[static_cast<size_t>(k)] * c.rate_hz + 1e-6); };
      return cycles(row) > cycles(row - 1);
    }
  }
  return true;
}

bool RecordedMeasurements::next(MeasurementFrame& out, FaultInjector* faults) {
  if (row_ >= size()) return false;
  const int k = row_++;
  const auto kk = static_cast<size_t>(k);
  out.t = flight_->t_s[kk];
  if (configuration_ != nullptr && std::isfinite(configuration_->value[kk])) out.configuration = configuration_->value[kk];
  for (int s = 0; s < kSignalCount; ++s) {
    const auto si = static_cast<size_t>(s);
    const RecordedColumn* c = column_[si];
    if (c == nullptr) {
      out.value[si] = std::numeric_limits<double>::quiet_NaN();
      out.flags[si] = 0;
      continue;
    }
    const CsvCell cell = c->cell.empty() ? CsvCell::number : c->cell[kk];
    if (cell == CsvCell::empty || !is_fresh(*c, s, k)) {  // no new sample: hold the last one
      out.value[si] = held_.value[si];
      out.flags[si] = held_.flags[si] & static_cast<std::uint8_t>(~kFresh);
      continue;
    }
    last_raw_[si] = c->value[kk];
    double v = c->value[kk];
    bool valid = cell == CsvCell::number;
    if (faults != nullptr && faults->affects(s)) v = faults->apply(s, out.t, v, &valid);
    out.value[si] = held_.value[si] = v;
    out.flags[si] = held_.flags[si] = static_cast<std::uint8_t>((valid ? kValid : 0) | kFresh);
  }
  return true;
}

}  // namespace fdi
