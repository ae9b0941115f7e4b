#pragma once
// Numeric tables from CSV files (recorded flights): a header row of column names, then one row of
// numbers per line. Parsing is strict: every cell of a requested column must be a whole decimal
// number (no units, no trailing text, no inf); empty and NaN cells are refused unless the
// column allows gaps. Every error is a ConfigError naming the file, the row and the column.
//
// Rows are numbered as the file's lines, the header being row 1, so that an editor's line number
// finds them. Fields may be double-quoted ("a, b"; "" for a quote); spaces around a field are
// ignored; a '\r' before the newline is ignored; blank lines are refused except at the end.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fdi {

// How a cell of a column that allows gaps was written.
enum class CsvCell : std::uint8_t { number, empty, nan };

struct CsvColumn {
  std::vector<double> value;  // NaN where the cell is empty or NaN
  std::vector<CsvCell> cell;  // per row; filled only for a column that allows gaps
};

class CsvReader {
 public:
  // Reads the header (the rows are parsed by `columns`). Throws ConfigError.
  explicit CsvReader(std::string path);

  const std::string& file() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  // Index of the column named `name`; refuses a name the header holds twice.
  std::optional<int> find(std::string_view name) const;

  struct Request {
    int index = 0;  // into header()
    bool allow_gaps = false;
    const char* no_gaps_reason = "";  // why an empty or NaN cell is refused, for the message
  };
  // Parses every row once and returns the requested columns, in the order asked. Refuses a row
  // with another number of fields than the header and any cell that is not a number as above.
  std::vector<CsvColumn> columns(const std::vector<Request>& requests) const;

  // The file row (line) of data row r, 0-based.
  static int row_of(int data_row) { return data_row + 2; }

  // "FILE: row N, column "NAME": MESSAGE" as a ConfigError.
  [[noreturn]] void fail_at(int data_row, int column, const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string path_;
  std::string text_;  // read once (read_source_file): the header and the columns come from it
  std::vector<std::string> header_;
};

// Splits one CSV line into fields (quotes removed, surrounding spaces trimmed). Exposed for tests.
std::vector<std::string> split_csv_line(std::string_view line);

}  // namespace fdi
