#include "fdi/parsing/csv_reader.hpp"

#include <sstream>

#include "fdi/parsing/source_files.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>

#include "fdi/parsing/config_error.hpp"

namespace fdi {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Fields of one line as views into it: quotes removed, an escaped quote ("") left as written
// (only header names are unescaped; a number never contains one). Reuses `out`'s storage.
void split_fields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  size_t i = 0;
  while (true) {
    size_t end = line.find(',', i);
    std::string_view field = trim(line.substr(i, end == std::string_view::npos ? end : end - i));
    if (field.size() >= 1 && field.front() == '"') {
      // A quoted field runs to its closing quote, commas included.
      const size_t open = line.find('"', i);
      size_t close = open + 1;
      while (true) {
        close = line.find('"', close);
        if (close == std::string_view::npos || close + 1 >= line.size() || line[close + 1] != '"') break;
        close += 2;
      }
      if (close == std::string_view::npos) close = line.size();  // unterminated: to the end
      field = line.substr(open + 1, close - open - 1);
      end = line.find(',', close);
    }
    out.push_back(field);
    if (end == std::string_view::npos) return;
    i = end + 1;
  }
}

std::string unescape(std::string_view s) {
  std::string r;
  for (size_t i = 0; i < s.size(); ++i) {
    r += s[i];
    if (s[i] == '"' && i + 1 < s.size() && s[i + 1] == '"') ++i;
  }
  return r;
}

bool read_line(std::istream& in, std::string& line) {
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

bool is_blank(std::string_view s) { return trim(s).empty(); }

enum class Parsed { number, empty, nan, bad, infinite };

Parsed parse_number(std::string_view s, double& out) {
  if (s.empty()) return Parsed::empty;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  const auto [end, ec] = std::from_chars(first, last, out, std::chars_format::general);
  if (ec != std::errc() || end != last) return Parsed::bad;
  if (std::isnan(out)) return Parsed::nan;
  if (std::isinf(out)) return Parsed::infinite;
  return Parsed::number;
}

}  // namespace

std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string_view> views;
  split_fields(line, views);
  std::vector<std::string> out;
  out.reserve(views.size());
  for (std::string_view v : views) out.push_back(unescape(v));
  return out;
}

CsvReader::CsvReader(std::string path) : path_(std::move(path)), text_(read_source_file(path_)) {
  std::istringstream in(text_);
  std::string line;
  if (!read_line(in, line) || is_blank(line))
    fail("expected a header row of column names on row 1, found " +
         std::string(in ? "a blank line" : "an empty file"));
  header_ = split_csv_line(line);
}

void CsvReader::fail(const std::string& message) const { throw ConfigError(path_, 0, 0, "", message); }

void CsvReader::fail_at(int data_row, int column, const std::string& message) const {
  const std::string col = column >= 0 ? fmt::format(", column \"{}\"", header_[static_cast<size_t>(column)]) : "";
  fail(fmt::format("row {}{}: {}", row_of(data_row), col, message));
}

std::optional<int> CsvReader::find(std::string_view name) const {
  std::optional<int> found;
  for (size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] != name) continue;
    if (found)
      fail(fmt::format("column \"{}\" appears twice in the header (columns {} and {})", name,
                       *found + 1, i + 1));
    found = static_cast<int>(i);
  }
  return found;
}

std::vector<CsvColumn> CsvReader::columns(const std::vector<Request>& requests) const {
  std::istringstream in(text_);
  std::string line;
  read_line(in, line);  // the header, read by the constructor
  std::vector<CsvColumn> out(requests.size());
  std::vector<std::string_view> fields;
  int row = 0;
  int blank_row = -1;  // first of the blank rows seen so far; refused if data follows
  for (; read_line(in, line); ++row) {
    if (is_blank(line)) {
      if (blank_row < 0) blank_row = row;
      continue;
    }
    if (blank_row >= 0) fail_at(blank_row, -1, "blank row inside the data");
    split_fields(line, fields);
    if (fields.size() != header_.size())
      fail_at(row, -1, fmt::format("expected {} values (one per column of the header), found {}",
                                   header_.size(), fields.size()));
    for (size_t k = 0; k < requests.size(); ++k) {
      const Request& r = requests[k];
      const std::string_view cell = fields[static_cast<size_t>(r.index)];
      double v = 0.0;
      const Parsed p = parse_number(cell, v);
      switch (p) {
        case Parsed::number: break;
        case Parsed::bad:
          fail_at(row, r.index, fmt::format("expected a number, found \"{}\"", cell));
        case Parsed::infinite:
          fail_at(row, r.index, fmt::format("expected a finite number, found \"{}\"", cell));
        case Parsed::empty:
        case Parsed::nan:
          if (!r.allow_gaps)
            fail_at(row, r.index, fmt::format("{} ({})", p == Parsed::empty ? "empty cell" : "NaN",
                                              r.no_gaps_reason));
          v = std::nan("");
          break;
      }
      out[k].value.push_back(v);
      if (r.allow_gaps)
        out[k].cell.push_back(p == Parsed::number ? CsvCell::number
                              : p == Parsed::empty ? CsvCell::empty
                                                   : CsvCell::nan);
    }
  }
  return out;
}

}  // namespace fdi
