#pragma once
// A CSV of numbers with its header, as the test suites read fdibench's time histories (replay,
// stored histories): NaN for an empty cell; header fields may be quoted (RFC 4180: estimator
// variant names hold commas).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace fdi::test {

struct NumericCsv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // The index of column `name`; a test failure (and 0, a valid index) when there is none.
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

inline std::vector<std::string> csv_header_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

inline NumericCsv parse_numeric_csv(const std::string& text) {
  NumericCsv c;
  std::istringstream in(text);
  std::string line, cell;
  std::getline(in, line);
  c.header = csv_header_fields(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream r(line);
    while (std::getline(r, cell, ',')) row.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

}  // namespace fdi::test
