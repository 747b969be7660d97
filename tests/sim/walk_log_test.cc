// The log's schema is declared once (sim::LogColumns()): the header and every row come from it,
// and every column the Python scripts read is in it.

#include "sim/walk_log.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/data_dir.h"
#include "sim/walk_runner.h"
#include "sim_testing.h"

namespace lipwalk::sim {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

std::set<std::string> TableNames() {
  std::set<std::string> names;
  for (const LogColumn& column : LogColumns()) names.insert(column.name);
  return names;
}

TEST(WalkLogTest, ColumnNamesAreUnique) { EXPECT_EQ(TableNames().size(), LogColumns().size()); }

TEST(WalkLogTest, HeaderAndRowsFollowTheTable) {
  WalkConfig scenario;
  scenario.sim.duration_s = 0.2;
  const std::filesystem::path dir = testing::TempDir("log_schema");
  RunOptions options;
  options.out_dir = dir.string();
  RunWalk(scenario, {}, options);
  std::ifstream log(dir / "log.csv");
  std::string line;
  ASSERT_TRUE(std::getline(log, line));
  std::vector<std::string> expected;
  for (const LogColumn& column : LogColumns()) expected.push_back(column.name);
  EXPECT_EQ(Split(line), expected);
  int rows = 0;
  while (std::getline(log, line)) {
    EXPECT_EQ(Split(line).size(), expected.size()) << "row " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, 20);  // 0.2 s at 100 Hz
  std::filesystem::remove_all(dir);
}

// The in-memory log (RunOptions::record_log, the Python binding's log()) has log.csv's rows: the
// same count, and each value written with the log's formatting is the file's cell.
TEST(WalkLogTest, RecorderHoldsTheRowsOfTheFile) {
  WalkConfig scenario;
  scenario.sim.duration_s = 0.35;
  scenario.sim.log_rate_hz = 40;  // a row every 25 ticks
  scenario.world.sensors.encoder_noise_rad = 1e-3;
  const std::filesystem::path dir = testing::TempDir("log_recorder");
  RunOptions options;
  options.out_dir = dir.string();
  options.record_log = true;
  WalkSession session(scenario, scenario, options);
  while (!session.done()) session.Tick();
  const WalkLogRecorder& recorder = *session.recorded_log();
  const std::vector<LogColumn>& columns = LogColumns();
  ASSERT_EQ(recorder.columns().size(), columns.size());
  std::vector<std::string> rows_text;
  for (std::size_t r = 0; r < recorder.rows(); ++r) {
    std::ostringstream row;
    row << std::setprecision(6);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double value = recorder.columns()[c][r];
      if (c > 0) row << ',';
      switch (columns[c].kind) {
        case LogValueKind::kReal: row << value; break;
        case LogValueKind::kInteger: row << static_cast<int>(value); break;
        case LogValueKind::kCharacter: row << static_cast<char>(value); break;
      }
    }
    rows_text.push_back(row.str());
  }
  session.Finish();
  std::ifstream log(dir / "log.csv");
  std::string line;
  ASSERT_TRUE(std::getline(log, line));  // the header
  std::vector<std::string> file_rows;
  while (std::getline(log, line)) file_rows.push_back(line);
  EXPECT_EQ(file_rows.size(), 14u);  // 350 ticks (0 to 349), a row every 25: 0, 25, ..., 325
  EXPECT_EQ(rows_text, file_rows);
  std::filesystem::remove_all(dir);
}

// The scripts declare the columns they read (report.REQUIRED_COLUMNS, check_run.LOG_COLUMNS,
// experiment_results.LOG_COLUMNS); each must be a column of the table.
TEST(WalkLogTest, EveryColumnTheScriptsReadIsInTheTable) {
  const std::string python = "/usr/bin/python3";
  if (!std::filesystem::exists(python)) GTEST_SKIP() << python << " is not installed";
  const std::filesystem::path scripts = DataDir() / "scripts";
  const std::string program =
      "import sys; sys.path.insert(0, sys.argv[1]); "
      "import report, check_run, experiment_results; "
      "[print(m.__name__, c) for m, cs in ((report, report.REQUIRED_COLUMNS), "
      "(check_run, check_run.LOG_COLUMNS), (experiment_results, experiment_results.LOG_COLUMNS)) "
      "for c in cs]";
  const std::string command = python + " -c '" + program + "' '" + scripts.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) {
    output.append(buffer, n);
  }
  ASSERT_EQ(::pclose(pipe), 0) << command << "\n" << output;
  const std::set<std::string> table = TableNames();
  std::set<std::string> scripts_seen;
  std::stringstream lines(output);
  int used = 0;
  for (std::string script, column; lines >> script >> column; ++used) {
    scripts_seen.insert(script);
    EXPECT_TRUE(table.count(column))
        << script << " reads column '" << column << "', which the log does not have";
  }
  EXPECT_EQ(scripts_seen.size(), 3u) << output;
  EXPECT_GT(used, 10);
}

}  // namespace
}  // namespace lipwalk::sim
