#include "zone_sim/experiment/compare.h"

#include <gtest/gtest.h>

#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/epw.h"

namespace plugtherm::sim::experiment {
namespace {

const std::string kData = PLUGTHERM_TEST_DATA_DIR;

// The baselines' start times: each fixed set-point and the schedule shows its best in hindsight,
// never worse than at nfq's own hours, and in the home at tr = 1 a shorter one than nfq's.
TEST(Compare, BaselinesRunAtTheirBestStartTime) {
  auto home = building::LoadBuildingSpec(kData + "/buildings/athens_home.toml");
  auto epw = weather::ReadEpw(kData + "/weather/GRC_Athens.167160_IWEC.epw");
  ASSERT_TRUE(home.ok() && epw.ok());
  const weather::WeatherSeries weather(std::move(epw).value());
  CompareOptions o;
  o.building = &*home;
  o.weather = &weather;
  o.seasons = {Season::kWinter};
  o.seeds = {1};
  o.tradeoffs = {1.0};
  o.learning = {};
  o.nfq = control::PresetConfig(control::ControllerVariant::kNfq);
  o.paper = control::PresetConfig(control::ControllerVariant::kNfqPaper);
  o.days = 7;
  o.threads = 1;
  auto best = RunCompare(o);
  o.best_start_times = false;
  auto fixed = RunCompare(o);
  ASSERT_TRUE(best.ok() && fixed.ok());
  const CompareCell& b = best->cells.at(0);
  const CompareCell& f = fixed->cells.at(0);
  int shorter = 0;
  for (const char* name : {"rbc:20", "rbc:22", "rbc:24", "schedule"}) {
    const ControllerRow* at_best = b.Find(name);
    const ControllerRow* at_nfq = f.Find(name);
    ASSERT_TRUE(at_best && at_nfq) << name;
    EXPECT_EQ(at_nfq->warm_up_hours, o.nfq.precondition_hours) << name;
    EXPECT_GE(at_best->warm_up_hours, 0) << name;
    EXPECT_LE(at_best->warm_up_hours, o.nfq.precondition_hours) << name;
    if (at_best->admissible == at_nfq->admissible) EXPECT_LE(at_best->j.mean, at_nfq->j.mean) << name;
    shorter += at_best->warm_up_hours < at_nfq->warm_up_hours;
    EXPECT_NE(at_best->Label().find(" h)"), std::string::npos) << at_best->Label();
  }
  EXPECT_GT(shorter, 0) << "at tr = 1 a start later than nfq's longest lead should pay";
  EXPECT_EQ(b.Find("oracle")->warm_up_hours, -1);
}

}  // namespace
}  // namespace plugtherm::sim::experiment
