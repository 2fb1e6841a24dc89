#include "zone_sim/experiment/run_summary.h"

#include <cstring>
#include <gtest/gtest.h>

namespace plugtherm::sim::experiment {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

RunSummary Awkward() {
  RunSummary s;
  s.total.energy_kwh = 0.1 + 0.2;  // no short decimal
  s.total.mean_abs_pmv = 1.0 / 3.0;
  s.total.frac_abs_pmv_gt_0_75 = 5e-324;  // the smallest subnormal
  s.total.cost_eur = 123456789.123456789;
  s.total.occupied_steps = 12960;
  s.total.model_decisions = INT64_C(9007199254740993);  // not a double
  s.first_days.mean_abs_pmv = 0.7071067811865476;
  s.moves.reversals_per_day = 2.0 / 7.0;
  s.total.changeover = true;
  return s;
}

// What a cluster's task writes reads back as the same bits, so its report equals the in-process one.
TEST(RunSummary, ReadsBackTheSameBitsFromText) {
  const RunSummary s = Awkward();
  const auto back = SummaryFromJson(nlohmann::json::parse(SummaryToJson(s).dump()));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_TRUE(SameBits(back->total.energy_kwh, s.total.energy_kwh));
  EXPECT_TRUE(SameBits(back->total.mean_abs_pmv, s.total.mean_abs_pmv));
  EXPECT_TRUE(SameBits(back->total.frac_abs_pmv_gt_0_75, s.total.frac_abs_pmv_gt_0_75));
  EXPECT_TRUE(SameBits(back->total.cost_eur, s.total.cost_eur));
  EXPECT_TRUE(SameBits(back->first_days.mean_abs_pmv, s.first_days.mean_abs_pmv));
  EXPECT_TRUE(SameBits(back->moves.reversals_per_day, s.moves.reversals_per_day));
  EXPECT_EQ(back->total.model_decisions, s.total.model_decisions);
  EXPECT_EQ(back->total.occupied_steps, 12960);
  EXPECT_TRUE(std::isnan(back->total.min_indoor_unoccupied_c)) << "no unoccupied step: null, read back as NaN";
  EXPECT_TRUE(back->total.changeover);
}

TEST(RunSummary, RefusesAResultThatLacksAFigure) {
  nlohmann::json j = SummaryToJson(Awkward());
  j.erase("reversals_per_day");
  EXPECT_NE(SummaryFromJson(j).status().message().find("reversals_per_day"), std::string::npos);
  j = SummaryToJson(Awkward());
  j["occupied_steps"] = 1.5;
  EXPECT_NE(SummaryFromJson(j).status().message().find("occupied_steps"), std::string::npos);
  EXPECT_FALSE(SummaryFromJson(nlohmann::json::array()).ok());
}

}  // namespace
}  // namespace plugtherm::sim::experiment
