#include "batch/report.h"

#include <gtest/gtest.h>

namespace standoff::batch {
namespace {

nlohmann::json okRun(int run, double nmpc_error, double lvfg_error, double nmpc_sep,
                     double lvfg_sep) {
  return {{"run", run},
          {"seed", 100 + run},
          {"status", "ok"},
          {"guidance",
           {{"nmpc", {{"mean_standoff_error_m", nmpc_error}, {"min_separation_m", nmpc_sep}}},
            {"lvfg", {{"mean_standoff_error_m", lvfg_error}, {"min_separation_m", lvfg_sep}}}}}};
}

nlohmann::json failedRun(int run) {
  return {{"run", run}, {"seed", 100 + run}, {"status", "failed"}, {"error", "SUMO failed: x"}};
}

std::vector<nlohmann::json> sampleRuns() {
  return {okRun(0, 10, 20, 900, 1000), okRun(1, 30, 25, 950, 940), failedRun(2),
          okRun(3, 20, 30, 800, 990)};
}

TEST(BatchReport, MeansAndPairedDifferenceMatchHandValues) {
  const nlohmann::json r = buildReport(sampleRuns(), {0, 1, 2, 3});
  const nlohmann::json& m = r["metrics"]["mean_standoff_error_m"];
  EXPECT_EQ(m["nmpc"]["n"], 3);
  EXPECT_DOUBLE_EQ(m["nmpc"]["mean"].get<double>(), 20.0);  // (10 + 30 + 20) / 3
  EXPECT_DOUBLE_EQ(m["lvfg"]["mean"].get<double>(), 25.0);  // (20 + 25 + 30) / 3
  // Differences -10, 5, -10: mean -5, s = sqrt(75), half = 4.302653 * sqrt(75) / sqrt(3) = 21.513.
  EXPECT_DOUBLE_EQ(m["nmpc_minus_lvfg"]["mean"].get<double>(), -5.0);
  EXPECT_NEAR(m["nmpc_minus_lvfg"]["ci95_low"].get<double>(), -5.0 - 21.513265, 1e-5);
  EXPECT_NEAR(m["nmpc_minus_lvfg"]["ci95_high"].get<double>(), -5.0 + 21.513265, 1e-5);
}

TEST(BatchReport, LowerErrorWins) {
  const nlohmann::json w =
      buildReport(sampleRuns(), {0, 1, 2, 3})["metrics"]["mean_standoff_error_m"]["wins"];
  EXPECT_EQ(w["nmpc"], 2);
  EXPECT_EQ(w["lvfg"], 1);
  EXPECT_EQ(w["tie"], 0);
}

TEST(BatchReport, HigherSeparationWins) {
  const nlohmann::json m = buildReport(sampleRuns(), {0, 1, 2, 3})["metrics"]["min_separation_m"];
  EXPECT_EQ(m["better"], "higher");
  EXPECT_EQ(m["wins"]["nmpc"], 1);  // only run 1: 950 > 940
  EXPECT_EQ(m["wins"]["lvfg"], 2);
}

// Runs whose laws carry the tracking and excursion metrics of summary.json.
std::vector<nlohmann::json> trackedRuns() {
  std::vector<nlohmann::json> runs;
  // (NMPC, LVFG) per run: NEES 2.5 vs 1.0, 1.9 vs 3.0; 2 s prediction RMSE 4 vs 6, 8 vs null.
  const double nees[2][2] = {{2.5, 1.0}, {1.9, 3.0}};
  for (int run = 0; run < 2; ++run) {
    nlohmann::json r = okRun(run, 10, 20, 900, 1000);
    for (int l = 0; l < 2; ++l) {
      nlohmann::json& law = r["guidance"][l == 0 ? "nmpc" : "lvfg"];
      law["target_nees"] = nees[run][l];
      law["max_standoff_error_m"] = 40.0 + l;
      law["p99_standoff_error_m"] = 30.0 + l;
      law["prediction_rmse_m"] = {{"2", 4.0 * (run + 1) + 2 * l}, {"4", 9.0}, {"8", nullptr}};
    }
    r["guidance"]["lvfg"]["prediction_rmse_m"]["2"] = run == 0 ? nlohmann::json(6.0) : nullptr;
    runs.push_back(r);
  }
  return runs;
}

TEST(BatchReport, ListsThePredictionErrorOfEachHorizonAndItsNulls) {
  const nlohmann::json m = buildReport(trackedRuns(), {0, 1})["metrics"];
  ASSERT_TRUE(m.contains("prediction_rmse_m.2"));
  EXPECT_EQ(m["prediction_rmse_m.2"]["nmpc"]["n"], 2);
  EXPECT_DOUBLE_EQ(m["prediction_rmse_m.2"]["nmpc"]["mean"].get<double>(), 6.0);  // (4 + 8) / 2
  EXPECT_EQ(m["prediction_rmse_m.2"]["lvfg"]["n"], 1);                            // run 1's is null
  EXPECT_EQ(m["prediction_rmse_m.2"]["better"], "lower");
  EXPECT_DOUBLE_EQ(m["prediction_rmse_m.4"]["lvfg"]["mean"].get<double>(), 9.0);
  EXPECT_EQ(m["prediction_rmse_m.8"]["nmpc"]["n"], 0);
  EXPECT_TRUE(m["prediction_rmse_m.8"]["nmpc"]["mean"].is_null());
}

TEST(BatchReport, ListsTheExcursionMetrics) {
  const nlohmann::json m = buildReport(trackedRuns(), {0, 1})["metrics"];
  EXPECT_DOUBLE_EQ(m["max_standoff_error_m"]["lvfg"]["mean"].get<double>(), 41.0);
  EXPECT_DOUBLE_EQ(m["p99_standoff_error_m"]["nmpc"]["mean"].get<double>(), 30.0);
  EXPECT_EQ(m["max_standoff_error_m"]["wins"]["nmpc"], 2);
}

TEST(BatchReport, NeesCloserToTheDimensionWins) {
  const nlohmann::json m = buildReport(trackedRuns(), {0, 1})["metrics"]["target_nees"];
  EXPECT_EQ(m["better"], "closer to 2");
  // Run 0: |2.5 - 2| < |1.0 - 2|, NMPC; run 1: |1.9 - 2| < |3.0 - 2|, NMPC. Lower would split.
  EXPECT_EQ(m["wins"]["nmpc"], 2);
  EXPECT_EQ(m["wins"]["lvfg"], 0);
  EXPECT_DOUBLE_EQ(m["nmpc"]["mean"].get<double>(), 2.2);
}

TEST(BatchReportMarkdown, ListsTheTrackingAndExcursionMetrics) {
  const std::string md = reportMarkdown(buildReport(trackedRuns(), {0, 1}), "");
  for (const char* name :
       {"`target_nees`", "`prediction_rmse_m.2`", "`prediction_rmse_m.4`", "`prediction_rmse_m.8`",
        "`max_standoff_error_m`", "`p99_standoff_error_m`", "closer to 2"})
    EXPECT_NE(md.find(name), std::string::npos) << name;
  const std::string sweep = sweepReportMarkdown(
      buildSweepReport("link.delay_steps", {{"0", buildReport(trackedRuns(), {0, 1})}}));
  EXPECT_NE(sweep.find("## `target_nees` (closer to 2 is better)"), std::string::npos);
}

TEST(BatchReport, CountsFailuresAndMissingRuns) {
  const nlohmann::json r = buildReport(sampleRuns(), {0, 1, 2, 3, 4});
  EXPECT_EQ(r["runs"]["expected"], 5);
  EXPECT_EQ(r["runs"]["recorded"], 4);
  EXPECT_EQ(r["runs"]["ok"], 3);
  EXPECT_EQ(r["runs"]["failed"], 1);
  EXPECT_EQ(r["runs"]["missing"], nlohmann::json::array({4}));
  EXPECT_EQ(r["runs"]["failed_runs"][0]["run"], 2);
  EXPECT_EQ(r["runs"]["failed_runs"][0]["error"], "SUMO failed: x");
}

TEST(BatchReport, DoesNotDependOnRecordOrder) {
  std::vector<nlohmann::json> reversed = sampleRuns();
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_EQ(reportJsonText(buildReport(sampleRuns(), {0, 1, 2, 3})),
            reportJsonText(buildReport(reversed, {3, 2, 1, 0})));
}

TEST(BatchReport, PairsOnlyRunsWhereBothLawsSucceeded) {
  std::vector<nlohmann::json> runs = sampleRuns();
  runs[0]["guidance"].erase("lvfg");
  const nlohmann::json m = buildReport(runs, {0, 1, 2, 3})["metrics"]["mean_standoff_error_m"];
  EXPECT_EQ(m["nmpc"]["n"], 3);
  EXPECT_EQ(m["lvfg"]["n"], 2);
  EXPECT_EQ(m["nmpc_minus_lvfg"]["n"], 2);
}

TEST(BatchReport, MissingMetricHasNoMean) {
  const nlohmann::json m = buildReport(sampleRuns(), {0, 1, 2, 3})["metrics"]["uv_consumption"];
  EXPECT_EQ(m["nmpc"]["n"], 0);
  EXPECT_TRUE(m["nmpc"]["mean"].is_null());
}

TEST(BatchReport, WithoutWallClockDropsOnlySolveTimes) {
  const nlohmann::json r = withoutWallClockMetrics(buildReport(sampleRuns(), {0, 1, 2, 3}));
  EXPECT_FALSE(r["metrics"].contains("solve_us_mean"));
  EXPECT_FALSE(r["metrics"].contains("solve_us_p99"));
  EXPECT_TRUE(r["metrics"].contains("mean_standoff_error_m"));
}

TEST(BatchReportMarkdown, ListsEveryMetricAndTheFailedRun) {
  const std::string md = reportMarkdown(buildReport(sampleRuns(), {0, 1, 2, 3}), "fig.png");
  for (const MetricSpec& spec : reportMetrics())
    EXPECT_NE(md.find(std::string("`") + spec.name + "`"), std::string::npos) << spec.name;
  EXPECT_NE(md.find("SUMO failed: x"), std::string::npos);
  EXPECT_NE(md.find("higher"), std::string::npos);
  EXPECT_NE(md.find("fig.png"), std::string::npos);
}

TEST(SweepReport, PutsTheValuesSideBySide) {
  const nlohmann::json a = buildReport(sampleRuns(), {0, 1, 2, 3});
  const nlohmann::json s = buildSweepReport("nmpc.horizon", {{"4", a}, {"8", a}});
  ASSERT_EQ(s["values"].size(), 2u);
  EXPECT_EQ(s["values"][1]["value"], "8");
  const std::string md = sweepReportMarkdown(s);
  EXPECT_NE(md.find("| 4 |"), std::string::npos);
  EXPECT_NE(md.find("| 8 |"), std::string::npos);
}

}  // namespace
}  // namespace standoff::batch
