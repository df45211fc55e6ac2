// The repeat summary's statistics against values worked by hand, and the
// summary.json layout of docs/output.md ("Repeats").
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "grist/sim/repeat_summary.hpp"

using namespace grist;
using nlohmann::json;

TEST(RepeatSummary, SampleStatisticsOfAClassicSet) {
  // 2 4 4 4 5 5 7 9: mean 5, squared deviations sum to 32, so the sample
  // variance is 32/7 (the population one, 32/8 = 4, would give std 2).
  const json s = fieldStatistics({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s["mean"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(s["std"].get<double>(), std::sqrt(32.0 / 7.0));
  EXPECT_EQ(s["min"].get<double>(), 2.0);
  EXPECT_EQ(s["max"].get<double>(), 9.0);
  EXPECT_EQ(s["count"].get<int>(), 8);
  EXPECT_EQ(s["values"], json({2, 4, 4, 4, 5, 5, 7, 9}));
}

TEST(RepeatSummary, NullsAreSkippedCountedAndKeptInPlace) {
  // 0.5, null, 0.25, 1.0: mean 1.75/3; deviations -1/12, -1/3, 5/12 ->
  // squares (1 + 16 + 25)/144 = 42/144, / (3 - 1) = 7/48.
  const json s = fieldStatistics({0.5, nullptr, 0.25, 1.0});
  EXPECT_DOUBLE_EQ(s["mean"].get<double>(), 1.75 / 3.0);
  EXPECT_DOUBLE_EQ(s["std"].get<double>(), std::sqrt(7.0 / 48.0));
  EXPECT_EQ(s["min"].get<double>(), 0.25);
  EXPECT_EQ(s["max"].get<double>(), 1.0);
  EXPECT_EQ(s["count"].get<int>(), 3);
  EXPECT_EQ(s["values"], json::parse("[0.5, null, 0.25, 1.0]"));
}

TEST(RepeatSummary, OneValueHasZeroStdAndNoValueHasNullStatistics) {
  const json one = fieldStatistics({0.61});
  EXPECT_EQ(one["std"].get<double>(), 0.0);
  EXPECT_EQ(one["mean"].get<double>(), 0.61);
  const json none = fieldStatistics({nullptr, nullptr});
  EXPECT_EQ(none["count"].get<int>(), 0);
  EXPECT_TRUE(none["mean"].is_null() && none["std"].is_null() && none["min"].is_null() && none["max"].is_null());
  EXPECT_EQ(none["values"], json::parse("[null, null]"));
}

TEST(RepeatSummary, EveryNumericFieldOfEveryMeasurement) {
  const json a = json::parse(R"({"scenario": "s.yaml", "name": "bed", "seed": 11, "measurements": {
      "phi": {"type": "packing_fraction", "value": 0.5, "unit": "-", "region": {"min": [0, 0, 0]},
              "reference": {"value": 0.61, "uncertainty": 0.01}},
      "h": {"type": "bed_height", "value": 0.010, "unit": "m", "slice": 0.001, "bottom": 0.0, "solid_volume": 2.0}}})");
  const json b = json::parse(R"({"scenario": "s.yaml", "name": "bed", "seed": 12, "measurements": {
      "phi": {"type": "packing_fraction", "value": 0.75, "unit": "-", "region": {"min": [0, 0, 0]},
              "reference": {"value": 0.61, "uncertainty": 0.01}},
      "h": {"type": "bed_height", "value": null, "reason": "no particles", "unit": "m", "slice": 0.001,
            "bottom": 0.0, "solid_volume": 4.0, "flag": true},
      "late": {"type": "bulk_density", "value": 1500, "unit": "kg/m3"}}})");
  const json s = summariseRepeats({a, b}, {11, 12}, {"repeat_00", "repeat_01"});
  EXPECT_EQ(s["scenario"], "s.yaml");
  EXPECT_EQ(s["name"], "bed");
  EXPECT_EQ(s["repeats"], 2);
  EXPECT_EQ(s["seeds"], json({11, 12}));
  EXPECT_EQ(s["runs"], json({"repeat_00", "repeat_01"}));
  const json& phi = s["measurements"]["phi"];
  EXPECT_EQ(phi["type"], "packing_fraction");
  EXPECT_EQ(phi["unit"], "-");
  EXPECT_EQ(phi["reference"], a["measurements"]["phi"]["reference"]);
  EXPECT_EQ(phi["value"]["mean"].get<double>(), 0.625);
  EXPECT_DOUBLE_EQ(phi["value"]["std"].get<double>(), 0.25 / std::sqrt(2.0));  // |a - b| / sqrt(2)
  EXPECT_FALSE(phi.contains("region"));  // not a number
  const json& h = s["measurements"]["h"];
  EXPECT_EQ(h["value"]["count"], 1);
  EXPECT_EQ(h["value"]["values"], json::parse("[0.010, null]"));
  EXPECT_EQ(h["solid_volume"]["mean"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(h["solid_volume"]["std"].get<double>(), std::sqrt(2.0));
  EXPECT_EQ(h["slice"]["std"].get<double>(), 0.0);
  EXPECT_FALSE(h.contains("flag"));    // a boolean is no measurement
  EXPECT_FALSE(h.contains("reason"));  // nor a string
  const json& late = s["measurements"]["late"];  // only run 1 has it
  EXPECT_EQ(late["type"], "bulk_density");
  EXPECT_EQ(late["value"]["values"], json::parse("[null, 1500]"));
  EXPECT_EQ(late["value"]["mean"].get<double>(), 1500.0);
}
