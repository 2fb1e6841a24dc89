#include "zone_sim/experiment/table1_record.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

namespace plugtherm::sim::experiment {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

RunResult AwkwardRun() {
  RunResult r;
  r.total.energy_kwh = 0.1 + 0.2;
  r.total.retrains = 91;
  r.wall_seconds = 1.0 / 7.0;
  r.daily_msatd = {1.0 / 3.0, 5e-324, 0};
  for (int i = 0; i < 4; ++i) {
    TrajectoryPoint p{};
    p.time = 600 * i;
    p.outdoor_c = -3.1 + i / 3.0;
    p.air_c = 21.0 + std::sqrt(2.0) * i;
    p.pmv = i == 2 ? NAN : -0.1 * i;  // a PMV outside ISO 7730's ranges
    r.trajectory.push_back(p);
  }
  return r;
}

// What a cluster's task writes reads back as the same bits, so table1's report from Slurm equals
// the in-process one.
TEST(Table1Record, ReadsBackTheSameBitsFromText) {
  const RunResult r = AwkwardRun();
  const auto back = Table1RecordFromJson(nlohmann::json::parse(Table1RecordToJson(r).dump()));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_TRUE(SameBits(back->total.energy_kwh, r.total.energy_kwh));
  EXPECT_EQ(back->total.retrains, 91);
  EXPECT_TRUE(SameBits(back->wall_seconds, r.wall_seconds));
  ASSERT_EQ(back->daily_msatd.size(), 3u);
  for (size_t d = 0; d < 3; ++d) EXPECT_TRUE(SameBits(back->daily_msatd[d], r.daily_msatd[d])) << d;
  ASSERT_EQ(back->trajectory.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(SameBits(back->trajectory[i].outdoor_c, r.trajectory[i].outdoor_c)) << i;
    EXPECT_TRUE(SameBits(back->trajectory[i].air_c, r.trajectory[i].air_c)) << i;
    if (i == 2) EXPECT_TRUE(std::isnan(back->trajectory[i].pmv)) << "null reads back as NaN";
    else EXPECT_TRUE(SameBits(back->trajectory[i].pmv, r.trajectory[i].pmv)) << i;
  }
}

TEST(Table1Record, RefusesARecordThatLacksOrMistypesAFigure) {
  nlohmann::json j = Table1RecordToJson(AwkwardRun());
  j["trajectory"].erase("air_c");
  EXPECT_NE(Table1RecordFromJson(j).status().message().find("air_c"), std::string::npos);
  j = Table1RecordToJson(AwkwardRun());
  j["trajectory"]["pmv"].push_back(0.0);
  EXPECT_NE(Table1RecordFromJson(j).status().message().find("'pmv' has 5 points, not 4"), std::string::npos);
  j = Table1RecordToJson(AwkwardRun());
  j["daily_msatd"][1] = nullptr;  // a TD error is never NaN
  EXPECT_NE(Table1RecordFromJson(j).status().message().find("daily_msatd"), std::string::npos);
  j = Table1RecordToJson(AwkwardRun());
  j["summary"].erase("retrains");
  EXPECT_NE(Table1RecordFromJson(j).status().message().find("retrains"), std::string::npos);
  EXPECT_FALSE(Table1RecordFromJson(nlohmann::json::array()).ok());
}

}  // namespace
}  // namespace plugtherm::sim::experiment
