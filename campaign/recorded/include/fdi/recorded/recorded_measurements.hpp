#pragma once
// The measurements of a recorded flight (source: measurements_csv), one MeasurementFrame per row of
// its file, with faults added on top (Alcalay et al. did this with real flight data).
//
// Per signal and row: a number is a new sample (kFresh, by the column's `fresh` rule) and valid; a
// NaN cell is a lost sample (value NaN, kValid cleared); an empty cell is no new sample (the value
// and validity of the last one held, kFresh cleared). Between the samples of its rule a column's
// cells are not read (the value is held). A signal the map does not name is NaN and invalid on
// every frame. docs/recorded-flights.md.
#include <array>
#include <memory>

#include "fdi/models/faults/fault_injector.hpp"
#include "fdi/models/sensors/measurement_frame.hpp"
#include "fdi/recorded/recorded_flight.hpp"

namespace fdi {

class RecordedMeasurements {
 public:
  // `flight` must be of kind measurements_csv (std::invalid_argument otherwise).
  explicit RecordedMeasurements(std::shared_ptr<const RecordedFlight> flight);

  int size() const { return flight_->rows(); }
  // The next row's frame, in time order; false after the last. With `faults`, every new sample of
  // an affected signal goes through FaultInjector::apply and its faulty value is held until the
  // next sample, as in the sensor pipeline (fault, then sample-and-hold).
  bool next(MeasurementFrame& out, FaultInjector* faults = nullptr);

 private:
  bool is_fresh(const RecordedColumn& c, int signal, int row) const;

  std::shared_ptr<const RecordedFlight> flight_;
  std::array<const RecordedColumn*, kSignalCount> column_{};  // null: not in the file
  const RecordedColumn* configuration_ = nullptr;  // the flaps' position column, if the file has one
  MeasurementFrame held_;                     // the last sample of each signal (after faults)
  std::array<double, kSignalCount> last_raw_{};  // the last recorded number (FreshRule::on_change)
  int row_ = 0;
};

}  // namespace fdi
