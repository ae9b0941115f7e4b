#include "recorded_flight_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "fdi/parsing/source_files.hpp"
#include "fdi/config/environment_file.hpp"
#include "fdi/models/aircraft.hpp"
#include "fdi/models/sensors/measurement_frame.hpp"
#include "fdi/recorded/truth_plausibility.hpp"
#include "fdi/recorded/central_difference.hpp"
#include "fdi/recorded/recorded_flight.hpp"
#include "fdi/recorded/truth_columns.hpp"
#include "fdi/recorded/units.hpp"

namespace fdi {
namespace {

// A key of the column map.
struct Quantity {
  std::string key;
  Dimension dimension = Dimension::dimensionless;
  int component = 0;  // 1..3: a component of a vector, read all three or none
};

std::vector<Quantity> truth_quantities(int engines) {
  std::vector<Quantity> q;
  const TruthSample none;
  for_each_truth_column(none, engines, [&](const TruthColumn& c, double) {
    if (c.name != "t") q.push_back({column_name(c), c.dimension, c.component});  // t: source.time
  });
  return q;
}

Dimension signal_dimension(Channel c) {
  switch (c) {
    case Channel::alpha: case Channel::beta: case Channel::phi: case Channel::theta: case Channel::psi:
      return Dimension::angle;
    case Channel::ps: case Channel::pt: case Channel::eng_ps: return Dimension::pressure;
    case Channel::tt: case Channel::eng_tt: return Dimension::temperature;
    case Channel::vtas: case Channel::cas: case Channel::gps_vn: case Channel::gps_ve: case Channel::gps_vd:
      return Dimension::speed;
    case Channel::mach: case Channel::eng_mach: return Dimension::dimensionless;
    case Channel::fx: case Channel::fy: case Channel::fz: return Dimension::acceleration;
    case Channel::p: case Channel::q: case Channel::r: return Dimension::angular_rate;
    case Channel::gps_h: return Dimension::length;
  }
  return Dimension::dimensionless;
}

std::vector<Quantity> measurement_quantities() {
  std::vector<Quantity> q;
  for (int s = 0; s < kSignalCount; ++s)
    q.push_back({std::string(signal_name(s)), signal_dimension(signal_channel(s)), 0});
  // The flaps' position (MeasurementFrame::configuration), optional: without it, the first
  // configuration.
  q.push_back({"configuration", Dimension::dimensionless, 0});
  return q;
}

// The truth the sensors cannot do without, and what the file cannot derive (docs/recorded-flights.md).
const std::vector<std::string> kRequiredTruth = {"h", "V_tas", "alpha", "beta", "phi", "theta", "psi",
                                                 "p", "q", "r", "fx_cg", "fy_cg", "fz_cg"};

// Keys of a simulated flight, refused for a recorded one.
const std::vector<std::string> kSimulatedKeys = {"initial", "duration_s", "rate_hz", "controls",
                                                 "autopilot", "manoeuvres", "integrator"};
const std::vector<std::string> kWindKeys = {"wind_ned_mps", "wind_shear_ned_per_m",
                                            "shear_reference_altitude_m", "wind_table", "turbulence"};

// One column of the map, decoded.
struct Entry {
  const Quantity* quantity = nullptr;
  int csv_index = 0;
  UnitConversion unit;
  bool gaps = false;
  FreshRule fresh = FreshRule::every_row;
  double rate_hz = 0.0;
  std::optional<MapDecoder> at;  // its place in the flight file (none for the default map)
};

UnitConversion decode_unit(MapDecoder& e, Dimension dim) {
  const std::string u = e.string_or("unit", std::string(si_unit(dim)));
  const auto c = find_unit(dim, u);
  if (!c) e.fail_at("unit", fmt::format("expected {} unit ({}), found '{}'", dimension_name(dim), unit_names(dim), u));
  return *c;
}

// The CSV column named by `e.column` (default: `fallback`).
int decode_column(MapDecoder& e, const std::string& fallback, const CsvReader& csv) {
  const bool named = e.has("column");
  const std::string name = e.string_or("column", fallback);
  const auto idx = csv.find(name);
  if (idx) return *idx;
  const std::string msg = fmt::format("no column \"{}\" in {}", name, csv.file());
  if (named) e.fail_at("column", msg);
  e.fail(msg + " (the column defaults to the key's name)");
}

Entry decode_entry(MapDecoder e, const Quantity& q, const CsvReader& csv, RecordedKind kind) {
  Entry out;
  out.quantity = &q;
  out.csv_index = decode_column(e, q.key, csv);
  out.unit = decode_unit(e, q.dimension);
  if (kind == RecordedKind::measurements_csv) {
    out.gaps = e.boolean_or("gaps", false);
    const std::string fresh = e.choice_or("fresh", {"every_row", "on_change"}, "every_row");
    out.fresh = fresh == "on_change" ? FreshRule::on_change : FreshRule::every_row;
    if (const auto rate = e.optional_number("rate_hz", Range::positive())) {
      if (e.has("fresh")) e.fail_at("rate_hz", "give only one of fresh, rate_hz");
      out.fresh = FreshRule::rate;
      out.rate_hz = *rate;
    }
  } else {
    for (const char* k : {"gaps", "fresh", "rate_hz"})
      if (e.has(k))
        e.fail_at(k, "only for kind: measurements_csv (a recorded truth has a value on every row, "
                     "each a sample)");
  }
  out.at = e;
  e.finish();
  return out;
}

// The map of `source.columns`, or the default map: every quantity whose column the file has,
// under the quantity's own name, in SI.
std::vector<Entry> decode_columns(MapDecoder& source, const std::vector<Quantity>& quantities,
                                  const CsvReader& csv, RecordedKind kind) {
  std::vector<Entry> entries;
  if (auto cm = source.optional_map("columns")) {
    if (cm->has("t")) cm->fail_at("t", "the time column is given by source.time");
    for (const Quantity& q : quantities)
      if (auto e = cm->optional_map(q.key)) entries.push_back(decode_entry(*e, q, csv, kind));
    cm->finish();
  } else {
    for (const Quantity& q : quantities)
      if (const auto idx = csv.find(q.key)) {
        Entry e;
        e.quantity = &q;
        e.csv_index = *idx;
        // A frames CSV marks a lost sample NaN (and may leave a held one empty).
        e.gaps = kind == RecordedKind::measurements_csv;
        entries.push_back(std::move(e));
      }
  }
  return entries;
}

bool has_key(const std::vector<Entry>& entries, const std::string& key) {
  return std::any_of(entries.begin(), entries.end(), [&](const Entry& e) { return e.quantity->key == key; });
}

// Refuses a map without the truth the sensors need, and a vector given in part.
void check_truth_map(MapDecoder& source, const std::vector<Entry>& entries,
                     const std::vector<Quantity>& quantities, const CsvReader& csv) {
  const bool explicit_map = source.has("columns");
  // `why` completes the message: what the map needs.
  const auto refuse = [&](const std::string& what, const std::string& why) {
    if (explicit_map) source.fail_at("columns", fmt::format("{} ({})", what, why));
    source.fail(fmt::format("{} in {} ({}; without source.columns the columns are read by their "
                            "names in the truth CSV of fdibench simulate)",
                            what, csv.file(), why));
  };
  for (const std::string& k : kRequiredTruth)
    if (!has_key(entries, k))
      refuse(fmt::format("no column for '{}'", k),
             fmt::format("a recorded truth needs {}, and vn, ve, vd or wn, we, wd", fmt::join(kRequiredTruth, ", ")));
  if (!has_key(entries, "vn") && !has_key(entries, "vd") && !has_key(entries, "ve") &&
      !has_key(entries, "wn") && !has_key(entries, "we") && !has_key(entries, "wd"))
    refuse("no column for the ground velocity (vn, ve, vd) or the wind (wn, we, wd)",
           "give one, the other is derived");
  for (size_t i = 0; i + 2 < quantities.size(); ++i) {
    if (quantities[i].component != 1) continue;
    std::vector<std::string> given, all;
    for (size_t j = i; j < i + 3; ++j) {
      all.push_back(quantities[j].key);
      if (has_key(entries, quantities[j].key)) given.push_back(quantities[j].key);
    }
    if (!given.empty() && given.size() < 3)
      refuse(fmt::format("found {} only", fmt::join(given, ", ")), fmt::format("give all of {} or none", fmt::join(all, ", ")));
  }
}

struct TimeColumn {
  int csv_index = 0;
  UnitConversion unit;
};

TimeColumn decode_time(MapDecoder& source, const CsvReader& csv) {
  TimeColumn t;
  if (auto d = source.optional_map("time")) {
    t.csv_index = decode_column(*d, "t", csv);
    t.unit = decode_unit(*d, Dimension::time);
    d->finish();
    return t;
  }
  const auto idx = csv.find("t");
  if (!idx) source.fail(fmt::format("no column \"t\" in {} (name the time column with source.time)", csv.file()));
  t.csv_index = *idx;
  return t;
}

// Evenly spaced rows within kJitter of the median interval: a logger's clock jitters, but a
// missing row is a gap, refused (nothing is filled in). Returns the file's rate.
constexpr double kJitter = 0.1;

double check_time(const std::vector<double>& t, const CsvReader& csv, int column) {
  const int n = static_cast<int>(t.size());
  if (n < 2) csv.fail(fmt::format("expected at least 2 rows of data, found {}", n));
  for (int k = 1; k < n; ++k)
    if (!(t[k] > t[k - 1]))
      csv.fail_at(k, column, fmt::format("time not increasing: {:g} s after {:g} s on row {}", t[k],
                                         t[k - 1], CsvReader::row_of(k - 1)));
  std::vector<double> dt(static_cast<size_t>(n - 1));
  for (int k = 1; k < n; ++k) dt[k - 1] = t[k] - t[k - 1];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double nominal = sorted[sorted.size() / 2];
  for (int k = 1; k < n; ++k) {
    const double d = dt[k - 1];
    if (std::abs(d - nominal) <= kJitter * nominal) continue;
    if (d > nominal)
      csv.fail_at(k, column, fmt::format("a gap of {:g} s after t = {:g} s: rows must be evenly spaced "
                                         "at the file's interval, {:g} s ({:g} Hz)",
                                         d, t[k - 1], nominal, 1.0 / nominal));
    csv.fail_at(k, column, fmt::format("an interval of {:g} s after t = {:g} s: rows must be evenly "
                                       "spaced at the file's interval, {:g} s ({:g} Hz)",
                                       d, t[k - 1], nominal, 1.0 / nominal));
  }
  // A logger at a whole rate (100 Hz) gives that rate exactly, not 100.0000000001.
  const double rate = (n - 1) / (t[n - 1] - t[0]);
  return std::abs(rate - std::round(rate)) <= 1e-6 * rate ? std::round(rate) : rate;
}

// Where the truth is derived from the altitude, the altitude must be inside the atmosphere model.
void check_altitudes(const RecordedColumn& h, const AtmosphereOffsets& offsets, const CsvReader& csv,
                     int column) {
  AirState air;
  for (int k = 0; k < static_cast<int>(h.value.size()); ++k)
    if (!atmosphere(h.value[k], offsets, air))
      csv.fail_at(k, column, fmt::format("altitude {:g} m outside the atmosphere model ([{:g}, {:g}] m), "
                                         "which gives Ps and Ts where the file has none",
                                         h.value[k], kAtmosphereMinAltitude, kAtmosphereMaxAltitude));
}

// What completes a recorded truth: the flight's context, the checks of what is derived from the
// altitude, and the angular acceleration when the file lacks it.
void complete_truth(RecordedFlight& rec, const FlightSpec& f, const CsvReader& csv) {
  RecordedTruthContext& ctx = rec.truth;
  ctx.atmosphere = f.environment.atmosphere;
  ctx.gravity_mps2 = f.environment.gravity_mps2;
  ctx.iru_arm_body_m = Aircraft(f.aircraft).iru_arm();
  ctx.latitude0_rad = f.environment.earth.latitude0_rad;
  ctx.longitude0_rad = f.environment.earth.longitude0_rad;
  ctx.engine_count = static_cast<int>(f.aircraft.engines.size());
  if (rec.find("Ps") < 0 || rec.find("Ts") < 0) {
    const RecordedColumn& h = rec.columns[static_cast<size_t>(rec.find("h"))];
    check_altitudes(h, ctx.atmosphere, csv, *csv.find(h.column));
  }
  // A wrong sign or unit that every format check passes (truth_plausibility.hpp).
  if (const auto p = truth_plausibility_problem(rec, ctx.gravity_mps2))
    csv.fail(fmt::format("column \"{}\": {}", p->column, p->message));
  // Without the angular acceleration (the IRU's lever-arm term needs it), differentiate the
  // rates: second order, stated in docs/recorded-flights.md.
  if (rec.find("pdot") < 0) {
    for (const char* rate : {"p", "q", "r"}) {
      RecordedColumn c;
      c.key = std::string(rate) + "dot";
      c.value = central_difference(rec.t_s, rec.columns[static_cast<size_t>(rec.find(rate))].value);
      rec.columns.push_back(std::move(c));
    }
  }
}

void refuse_simulation_keys(MapDecoder& d) {
  for (const std::string& k : kSimulatedKeys)
    if (d.has(k))
      d.fail_at(k, fmt::format("a recorded flight (source:) takes its {} from its file; '{}' is for a "
                               "simulated flight",
                               k == "rate_hz" || k == "duration_s" ? "rate and duration" : "states", k));
}

}  // namespace

int RecordedFlight::find(const std::string& key) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i].key == key) return static_cast<int>(i);
  return -1;
}

void decode_recorded_flight(MapDecoder& d, FlightSpec& f) {
  refuse_simulation_keys(d);
  f.environment.gravity_mps2 = default_gravity(f.aircraft);
  if (auto air = d.optional_map("air")) {
    for (const std::string& k : kWindKeys)
      if (air->has(k))
        air->fail_at(k, "a recorded flight's wind is in its file (wn, we, wd, or derived from vn, ve, vd)");
    if (air->has("atmosphere_table"))
      air->fail_at("atmosphere_table", "a recorded flight's Ps and Ts come from constant offsets "
                                       "(delta_isa_K, baro_correction_m)");
    decode_air(*air, f.environment, f.turbulence);
  }
  if (auto earth = d.optional_map("earth")) decode_earth(*earth, f.environment);

  auto rec = std::make_shared<RecordedFlight>();
  MapDecoder source = d.map("source");
  rec->flight_file = f.file;
  rec->line = source.node().Mark().line + 1;
  rec->column = source.node().Mark().column + 1;
  rec->kind = source.choice("kind", {"truth_csv", "measurements_csv"}) == "truth_csv"
                  ? RecordedKind::truth_csv
                  : RecordedKind::measurements_csv;
  rec->csv_file = resolve_path(f.file, source.string("file"));
  if (!source_file_exists(rec->csv_file))
    source.fail_at("file", "file not found: " + rec->csv_file);
  const CsvReader csv(rec->csv_file);

  const int engines = static_cast<int>(f.aircraft.engines.size());
  const std::vector<Quantity> quantities =
      rec->kind == RecordedKind::truth_csv ? truth_quantities(engines) : measurement_quantities();
  const TimeColumn time = decode_time(source, csv);
  const std::vector<Entry> entries = decode_columns(source, quantities, csv, rec->kind);
  if (rec->kind == RecordedKind::truth_csv) {
    check_truth_map(source, entries, quantities, csv);
  } else if (entries.empty()) {
    source.fail(fmt::format("no signal column in {} (expected columns named as the frames CSV: "
                            "alpha_1, ..., eng_tt, or a source.columns map)",
                            csv.file()));
  }
  source.finish();
  d.finish();

  std::vector<CsvReader::Request> requests{{time.csv_index, false, "the time has no gaps"}};
  for (const Entry& e : entries)
    requests.push_back({e.csv_index, e.gaps,
                        rec->kind == RecordedKind::truth_csv
                            ? "a recorded truth has no gaps"
                            : "gaps: true in the column's map entry allows them"});
  std::vector<CsvColumn> cols = csv.columns(requests);

  std::vector<double>& t = cols[0].value;
  for (double& v : t) v = time.unit.to_si(v);
  f.rate_hz = check_time(t, csv, time.csv_index);
  rec->rate_hz = f.rate_hz;
  rec->t_s.resize(t.size());
  for (size_t k = 0; k < t.size(); ++k) rec->t_s[k] = t[k] - t[0];  // the flight starts at 0
  f.duration_s = rec->t_s.back();

  for (size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    RecordedColumn c;
    c.key = e.quantity->key;
    c.column = csv.header()[static_cast<size_t>(e.csv_index)];
    c.value = std::move(cols[i + 1].value);
    for (double& v : c.value) v = e.unit.to_si(v);
    c.cell = std::move(cols[i + 1].cell);
    c.fresh = e.fresh;
    c.rate_hz = e.rate_hz;
    if (c.fresh == FreshRule::rate && c.rate_hz > rec->rate_hz * (1.0 + 1e-9))
      e.at->fail_at("rate_hz", fmt::format("expected a rate up to the file's, {:g} Hz, found {:g}",
                                           rec->rate_hz, c.rate_hz));
    rec->columns.push_back(std::move(c));
  }

  if (rec->kind == RecordedKind::truth_csv) complete_truth(*rec, f, csv);
  f.recorded = std::move(rec);
}

}  // namespace fdi
