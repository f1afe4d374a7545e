#include "viscon/sim/results_json.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "viscon/common/error.h"

namespace viscon {
namespace {

MonteCarloResults sample() {
  MonteCarloResults r;
  r.scene = "fig3";
  r.trials = 10;
  r.successes = 8;
  r.failures = {{3, 2, FailureReason::kOutsideExpected, {0.25, 0.4}, {0.3, 0.45}, "step 2 ended"},
                {7, 1, FailureReason::kBounds, {-1.0, 0.5}, {-1.02, 0.49}, "step 1 touched"}};
  r.seed = 42;
  r.inflate = 3.0;
  r.threads = 2;
  r.wall_ms = 0.5;
  r.ms_per_trial = 0.05;
  return r;
}

TEST(ResultsJson, WritesTheDesignFormat) {
  const nlohmann::json j = nlohmann::json::parse(resultsToJson(sample()));
  EXPECT_EQ(j["format"], "viscon-results/1");
  EXPECT_EQ(j["world"], "model");
  EXPECT_EQ(j["scene"], "fig3");
  EXPECT_EQ(j["trials"], 10);
  EXPECT_EQ(j["successes"], 8);
  ASSERT_EQ(j["failures"].size(), 2u);
  // trials − successes == len(failures)
  EXPECT_EQ(j["trials"].get<int>() - j["successes"].get<int>(),
            static_cast<int>(j["failures"].size()));
  const auto& f = j["failures"][0];
  EXPECT_EQ(f["trial"], 3);
  EXPECT_EQ(f["step"], 2);
  EXPECT_EQ(f["reason"], "outside_expected");
  EXPECT_DOUBLE_EQ(f["point"][0].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(f["sensed"][1].get<double>(), 0.45);
  EXPECT_EQ(f["detail"], "step 2 ended");
  EXPECT_EQ(j["failures"][1]["reason"], "bounds");
  EXPECT_NEAR(j["ms_per_trial"].get<double>(), 0.05, 1e-9);
  EXPECT_NEAR(j["trials_per_second"].get<double>(), 20000.0, 1.0);
  EXPECT_EQ(j["seed"], 42u);
  EXPECT_DOUBLE_EQ(j["inflate"].get<double>(), 3.0);
}

// Traces: a column header, then one line per kept trial whose samples read back exactly
// (times to the microsecond); a results set without traces has neither key.
TEST(ResultsJson, WritesTracesOneLineEachWithTheirColumns) {
  EXPECT_FALSE(nlohmann::json::parse(resultsToJson(sample())).contains("traces"));
  MonteCarloResults r = sample();
  r.traces = {{0, true, {{0.0, 0, {0.5, 1.0}, {0.51, 1.0}, {0, 0}}, {0.25, 1, {0.125, 0.75}, {0.1, 0.7}, {-1.5, 2.0}}}},
              {3, false, {{0.0, 0, {0.4, 1.1}, {0.4, 1.1}, {0, 0}}}}};
  const std::string text = resultsToJson(r);
  const nlohmann::json j = nlohmann::json::parse(text);
  const std::vector<std::string> columns = {"t", "step", "x", "y", "sensed_x", "sensed_y", "force_x", "force_y"};
  EXPECT_EQ(j["trace_columns"].get<std::vector<std::string>>(), columns);
  ASSERT_EQ(j["traces"].size(), 2u);
  EXPECT_EQ(j["traces"][1]["trial"], 3);
  EXPECT_EQ(j["traces"][1]["success"], false);
  const auto& p = j["traces"][0]["points"][1];
  ASSERT_EQ(p.size(), columns.size());
  EXPECT_DOUBLE_EQ(p[0].get<double>(), 0.25);
  EXPECT_EQ(p[1], 1);
  EXPECT_DOUBLE_EQ(p[2].get<double>(), 0.125);
  EXPECT_DOUBLE_EQ(p[5].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(p[6].get<double>(), -1.5);
  EXPECT_EQ(j["failures"].size(), 2u);  // the summary is intact
  // One line per trace: the text grows by the columns, the key, the two traces and the
  // closing bracket, not by the samples.
  const std::string plain = resultsToJson(sample());
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n') - std::count(plain.begin(), plain.end(), '\n'), 5);
}

TEST(ResultsJson, WritesAFileAndReportsUnwritablePaths) {
  const std::string path = ::testing::TempDir() + "/results_json_test.json";
  writeResultsFile(sample(), path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), resultsToJson(sample()) + "\n");
  std::remove(path.c_str());
  EXPECT_THROW(writeResultsFile(sample(), "/nonexistent/dir/r.json"), InputError);
}

}  // namespace
}  // namespace viscon
