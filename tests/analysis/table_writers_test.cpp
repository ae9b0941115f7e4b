// The four table formats. Expected text is rebuilt here from the rows' own values with the
// documented number formats (table_numbers.hpp), so the tests pin the layout, not magic strings.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fdi/analysis/table_numbers.hpp"
#include "fdi/analysis/table_writers.hpp"

namespace fdi {
namespace table_writers_test {

std::vector<TableRow> sample_rows() {
  std::vector<RunRecord> runs;
  const auto detected = [](double dtp) {
    RunOutcome o;
    o.fault_free = false;
    o.detected = true;
    o.dtp = dtp;
    o.isolation_correct = true;
    return o;
  };
  for (double d : {0.0063, 0.0068, 0.0062}) runs.push_back({"oscillation_1", "aekf", false, detected(d), 60.0});
  for (double d : {0.16, 0.18, 0.14, 1.2}) runs.push_back({"runaway-slow-2", "aekf", false, detected(d), 60.0});
  runs.push_back({"runaway-slow-2", "aekf", true, RunOutcome{}, 0.0});
  RunOutcome fa;
  fa.false_alarm = true;
  fa.false_alarm_sensors = 1;
  runs.push_back({"fault-free", "aekf", false, RunOutcome{}, 1800.0});
  runs.push_back({"fault-free", "aekf", false, fa, 1800.0});
  RunOutcome miss;
  miss.fault_free = false;
  miss.missed = true;
  runs.push_back({"runaway-slow-2", "voter|median", false, miss, 60.0});
  return aggregate(runs);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The cells of the human-readable formats, in the documented column order.
std::vector<std::string> text_cells(const TableRow& r, std::string_view missing) {
  const auto pct = [&](double x) { return format_fixed(x, 1, missing); };
  const auto dtp = [&](double x) { return format_significant(x, 2, missing); };
  const std::string ci = std::isnan(r.detection_ci_low)
                             ? std::string(missing)
                             : fmt::format("[{}, {}]", pct(r.detection_ci_low), pct(r.detection_ci_high));
  return {r.fault_case,
          pct(r.detection_pct),
          dtp(r.dtp.mean),
          dtp(r.dtp.max),
          dtp(r.dtp.min),
          dtp(r.dtp.median),
          dtp(r.dtp.p95),
          ci,
          std::to_string(r.missed),
          std::to_string(r.late),
          std::to_string(r.false_alarms),
          format_significant(r.false_alarms_per_flight_hour, 2, missing),
          std::to_string(r.model_failures),
          pct(r.isolation_pct),
          std::to_string(r.runs),
          std::to_string(r.failed)};
}

// Rows split by flight (fdibench report --by flight): every format leads with the flight.
std::vector<TableRow> rows_by_flight() {
  RunOutcome o;
  o.fault_free = false;
  o.detected = true;
  o.dtp = 0.25;
  o.isolation_correct = true;
  const std::vector<RunRecord> runs = {{"case-3", "aekf", false, o, 60.0, "cruise"},
                                       {"case-3", "aekf", false, o, 60.0, "climb, turn"}};
  return aggregate(runs, true);
}

TEST(TablesByFlight, EveryFormatLeadsWithTheFlight) {
  const std::vector<TableRow> rows = rows_by_flight();
  ASSERT_EQ(rows.size(), 2u);
  const std::vector<std::string> md = lines_of(markdown_table(rows));
  ASSERT_GE(md.size(), 6u);
  EXPECT_TRUE(md[2].starts_with("| Flight | # | Detection (%) |")) << md[2];
  EXPECT_TRUE(md[3].starts_with("|---|---|---:|")) << md[3];
  EXPECT_TRUE(md[4].starts_with("| cruise | case-3 | 100.0 |")) << md[4];
  EXPECT_TRUE(md[5].starts_with("| climb, turn | case-3 | 100.0 |")) << md[5];

  const std::vector<std::string> csv = lines_of(csv_table(rows));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_TRUE(csv[0].starts_with("flight,fault_case,estimator,runs,")) << csv[0];
  EXPECT_TRUE(csv[1].starts_with("cruise,case-3,aekf,1,")) << csv[1];
  EXPECT_TRUE(csv[2].starts_with("\"climb, turn\",case-3,aekf,1,")) << csv[2];

  const auto json = nlohmann::ordered_json::parse(json_table(rows));  // keys in the written order
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[1]["flight"], "climb, turn");
  EXPECT_EQ(json[1].begin().key(), "flight");
  EXPECT_EQ(json[1]["fault_case"], "case-3");

  const std::string latex = latex_table(rows);
  EXPECT_NE(latex.find("\\begin{tabular}{llrrrrrrrrrrrrrrr}"), std::string::npos) << latex;
  EXPECT_NE(latex.find("Flight & \\# & Detection"), std::string::npos) << latex;
}

TEST(TablesByFlight, RowsOverEveryFlightKeepTheirColumns) {
  const std::vector<TableRow> rows = sample_rows();
  EXPECT_TRUE(csv_table(rows).starts_with("fault_case,estimator,"));
  EXPECT_FALSE(nlohmann::json::parse(json_table(rows))[0].contains("flight"));
  EXPECT_TRUE(markdown_table(rows).find("| Flight |") == std::string::npos);
}

TEST(TableNumbers, PrintLikeVanEykerenChuTable2) {
  EXPECT_EQ(format_significant(0.0063, 2, "-"), "0.0063");
  EXPECT_EQ(format_significant(0.16, 2, "-"), "0.16");
  EXPECT_EQ(format_significant(0.06, 2, "-"), "0.060");
  EXPECT_EQ(format_significant(0.0996, 2, "-"), "0.10");
  EXPECT_EQ(format_significant(1.234, 2, "-"), "1.2");
  EXPECT_EQ(format_significant(123.4, 2, "-"), "123");
  EXPECT_EQ(format_significant(0.0, 2, "-"), "0.0");
  EXPECT_EQ(format_significant(std::nan(""), 2, "-"), "-");
  EXPECT_EQ(format_fixed(100.0, 1, "-"), "100.0");
  EXPECT_EQ(format_exact(0.1), "0.1");
  EXPECT_EQ(std::stod(format_exact(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_exact(std::nan("")), "");
}

TEST(MarkdownTable, OneBlockPerEstimatorStartingWithTable2Columns) {
  const std::vector<TableRow> rows = sample_rows();
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::string> lines = lines_of(markdown_table(rows));
  const std::string header =
      "| # | Detection (%) | DTP mean | DTP max | DTP min | DTP median | DTP p95 | Detection 95 % CI (%) | "
      "Missed | Late | False alarms | False alarms per flight hour | Model failures | Isolation (%) | Runs | Failed |";
  std::string rule = "|---|";
  for (int i = 1; i < 16; ++i) rule += "---:|";
  const auto row_line = [](const TableRow& r, bool escape_pipe) {
    std::string s = "|";
    for (std::string c : text_cells(r, "—")) {
      if (escape_pipe && c.find('|') != std::string::npos) c.replace(c.find('|'), 1, "\\|");
      s += " " + c + " |";
    }
    return s;
  };
  const std::vector<std::string> expected = {"### aekf", "", header, rule, row_line(rows[0], false),
                                             row_line(rows[1], false), row_line(rows[2], false), "",
                                             "### voter\\|median", "", header, rule, row_line(rows[3], true)};
  EXPECT_EQ(lines, expected);
  EXPECT_TRUE(lines[4].starts_with("| oscillation_1 | 100.0 | 0.0064 | 0.0068 | 0.0062 |")) << lines[4];
}

TEST(CsvTable, EveryColumnAtFullPrecision) {
  const std::vector<TableRow> rows = sample_rows();
  const std::vector<std::string> lines = lines_of(csv_table(rows));
  ASSERT_EQ(lines.size(), rows.size() + 1);
  EXPECT_EQ(lines[0],
            "fault_case,estimator,runs,failed,detection_pct,detection_ci_low,detection_ci_high,dtp_mean,dtp_max,"
            "dtp_min,dtp_median,dtp_p95,missed,late,false_alarms,false_alarms_per_flight_hour,model_failures,"
            "isolation_pct");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TableRow& r = rows[i];
    const auto x = [](double v) { return format_exact(v); };
    const std::string expected = fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.fault_case, r.estimator, r.runs, r.failed,
        x(r.detection_pct), x(r.detection_ci_low), x(r.detection_ci_high), x(r.dtp.mean), x(r.dtp.max),
        x(r.dtp.min), x(r.dtp.median), x(r.dtp.p95), r.missed, r.late, r.false_alarms,
        x(r.false_alarms_per_flight_hour), r.model_failures, x(r.isolation_pct));
    EXPECT_EQ(lines[i + 1], expected);
  }
  // Full precision: the text reads back to the very same doubles.
  const std::string first_mean = fmt::format("{}", rows[0].dtp.mean);
  EXPECT_EQ(std::stod(first_mean), rows[0].dtp.mean);
}

TEST(CsvTable, QuotesFieldsWithCommasAndQuotes) {
  TableRow r;
  r.fault_case = "bias, \"large\"";
  r.estimator = "e";
  const std::vector<TableRow> rows = {r};
  EXPECT_EQ(lines_of(csv_table(rows))[1].substr(0, 20), "\"bias, \"\"large\"\"\",e,");
}

TEST(LatexTable, OneTabularWithABlockPerEstimatorAndEscapedText) {
  const std::vector<TableRow> rows = sample_rows();
  const std::vector<std::string> lines = lines_of(latex_table(rows));
  const auto escape = [](std::string s) {
    std::string out;
    for (char c : s) {
      if (c == '|') {
        out += "\\textbar{}";
        continue;
      }
      if (c == '_' || c == '%' || c == '#' || c == '&') out += '\\';
      out += c;
    }
    return out;
  };
  const auto row_line = [&](const TableRow& r) {
    const std::vector<std::string> cells = text_cells(r, "--");
    std::string s;
    for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? " & " : "") + escape(cells[i]);
    return s + " \\\\";
  };
  const std::vector<std::string> expected = {
      "% fdibench report (needs \\usepackage{booktabs})",
      "\\begin{tabular}{l" + std::string(15, 'r') + "}",
      "\\toprule",
      "\\# & Detection (\\%) & DTP mean & DTP max & DTP min & DTP median & DTP p95 & Detection 95 \\% CI (\\%) & "
      "Missed & Late & False alarms & False alarms per flight hour & Model failures & Isolation (\\%) & Runs & Failed "
      "\\\\",
      "\\midrule",
      "\\multicolumn{16}{l}{\\textbf{aekf}} \\\\",
      row_line(rows[0]),
      row_line(rows[1]),
      row_line(rows[2]),
      "\\midrule",
      "\\multicolumn{16}{l}{\\textbf{voter\\textbar{}median}} \\\\",
      row_line(rows[3]),
      "\\bottomrule",
      "\\end{tabular}"};
  EXPECT_EQ(lines, expected);
  EXPECT_NE(lines[6].find("oscillation\\_1"), std::string::npos);
}

TEST(JsonTable, AListOfObjectsWithExactlyTheIssueKeys) {
  const std::vector<TableRow> rows = sample_rows();
  const nlohmann::json j = nlohmann::json::parse(json_table(rows));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), rows.size());
  const std::set<std::string> keys = {"fault_case", "estimator", "runs", "detection_pct", "detection_ci_low",
                                      "detection_ci_high", "dtp_mean", "dtp_max", "dtp_min", "missed", "late",
                                      "false_alarms", "isolation_pct", "failed"};
  const auto number = [](const nlohmann::json& v, double x) {
    if (std::isnan(x)) return v.is_null();
    return v.is_number() && v.get<double>() == x;
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& o = j[i];
    const TableRow& r = rows[i];
    std::set<std::string> got;
    for (const auto& [k, v] : o.items()) got.insert(k);
    EXPECT_EQ(got, keys);
    EXPECT_EQ(o["fault_case"], r.fault_case);
    EXPECT_EQ(o["estimator"], r.estimator);
    EXPECT_EQ(o["runs"], r.runs);
    EXPECT_TRUE(number(o["detection_pct"], r.detection_pct));
    EXPECT_TRUE(number(o["detection_ci_low"], r.detection_ci_low));
    EXPECT_TRUE(number(o["detection_ci_high"], r.detection_ci_high));
    EXPECT_TRUE(number(o["dtp_mean"], r.dtp.mean));
    EXPECT_TRUE(number(o["dtp_max"], r.dtp.max));
    EXPECT_TRUE(number(o["dtp_min"], r.dtp.min));
    EXPECT_EQ(o["missed"], r.missed);
    EXPECT_EQ(o["late"], r.late);
    EXPECT_EQ(o["false_alarms"], r.false_alarms);
    EXPECT_TRUE(number(o["isolation_pct"], r.isolation_pct));
    EXPECT_EQ(o["failed"], r.failed);
  }
  EXPECT_TRUE(j[2]["detection_pct"].is_null());  // the fault-free row
}

TEST(TableFormat, NamesAndDispatch) {
  EXPECT_EQ(table_format_from_name("md"), TableFormat::markdown);
  EXPECT_EQ(table_format_from_name("markdown"), TableFormat::markdown);
  EXPECT_EQ(table_format_from_name("csv"), TableFormat::csv);
  EXPECT_EQ(table_format_from_name("latex"), TableFormat::latex);
  EXPECT_EQ(table_format_from_name("json"), TableFormat::json);
  EXPECT_FALSE(table_format_from_name("xlsx").has_value());
  const std::vector<TableRow> rows = sample_rows();
  EXPECT_EQ(write_table(rows, TableFormat::csv), csv_table(rows));
  EXPECT_EQ(write_table(rows, TableFormat::json), json_table(rows));
}

}  // namespace table_writers_test
}  // namespace fdi
