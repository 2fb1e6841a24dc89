#include "zone_sim/experiment/table1.h"

#include <gtest/gtest.h>

#include "zone_sim/building/building_spec.h"
#include "zone_sim/experiment/table1_record.h"
#include "zone_sim/experiment/table1_report.h"
#include "zone_sim/weather/epw.h"

namespace plugtherm::sim::experiment {
namespace {

Table1Run Fixed(double setpoint, double energy_kwh, double mean_abs_pmv, Season season = Season::kWinter) {
  Table1Run r;
  r.season = season;
  r.controller.kind = controllers::ControllerSpec::Kind::kFixed;
  r.controller.setpoint_c = setpoint;
  r.label = "rbc";
  r.result.total.energy_kwh = energy_kwh;
  r.result.total.mean_abs_pmv = mean_abs_pmv;
  return r;
}

// Fig. 5's line: the fixed set-points that no other beats in both energy and comfort, cheapest
// first, whatever order the runs came in; the other season's runs play no part.
TEST(Table1, TheFixedFrontHoldsOnlyTheUndominatedSetPoints) {
  const std::vector<Table1Run> runs = {Fixed(22, 140, 0.21), Fixed(20, 99, 0.38),  Fixed(23, 162, 0.26),
                                       Fixed(21, 120, 0.28), Fixed(27, 254, 0.90), Fixed(19, 50, 0.01, Season::kSummer)};
  const auto front = FixedParetoFront(ViewOf(runs, Season::kWinter));
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0]->controller.setpoint_c, 20);
  EXPECT_EQ(front[1]->controller.setpoint_c, 21);
  EXPECT_EQ(front[2]->controller.setpoint_c, 22);
}

// Runs made elsewhere (Table1Options::run_jobs, as a Slurm array's tasks make them) and read
// back from their records give the in-process table to the last digit; a result of the wrong
// length is refused, as is a wrong count.
TEST(Table1, RunsMadeElsewhereGiveTheSameTable) {
  const std::string data = PLUGTHERM_TEST_DATA_DIR;
  auto office = building::LoadBuildingSpec(data + "/buildings/athens_office.toml");
  auto epw = weather::ReadEpw(data + "/weather/GRC_Athens.167160_IWEC.epw");
  ASSERT_TRUE(office.ok() && epw.ok());
  const weather::WeatherSeries weather(std::move(epw).value());
  Table1Options o;
  o.building = &*office;
  o.weather = &weather;
  o.paper = control::PresetConfig(control::ControllerVariant::kNfqPaper);
  o.nfq = control::PresetConfig(control::ControllerVariant::kNfq);
  o.days = 2;
  auto here = RunTable1(o);
  ASSERT_TRUE(here.ok()) << here.status().ToString();
  Table1Options elsewhere = o;
  bool truncate = false;
  elsewhere.run_jobs = [&](size_t runs) -> Result<std::vector<RunResult>> {
    std::vector<RunResult> out;
    for (size_t i = 0; i < runs; ++i) {
      auto r = RunTable1Job(o, i);
      if (!r.ok()) return r.status();
      auto back = Table1RecordFromJson(nlohmann::json::parse(Table1RecordToJson(*r).dump()));
      if (!back.ok()) return back.status();
      if (truncate && i == 5) back->trajectory.pop_back();
      out.push_back(std::move(back).value());
    }
    return out;
  };
  auto there = RunTable1(elsewhere);
  ASSERT_TRUE(there.ok()) << there.status().ToString();
  EXPECT_EQ(Table1ToJson(o, *there).dump(), Table1ToJson(o, *here).dump());
  EXPECT_EQ(Table1ToMarkdown(o, *there, 1), Table1ToMarkdown(o, *here, 1));
  truncate = true;
  const Status short_run = RunTable1(elsewhere).status();
  EXPECT_NE(short_run.message().find("run 5"), std::string::npos) << short_run.ToString();
  elsewhere.run_jobs = [](size_t runs) -> Result<std::vector<RunResult>> { return std::vector<RunResult>(runs - 1); };
  EXPECT_NE(RunTable1(elsewhere).status().message().find("results for"), std::string::npos);
  EXPECT_FALSE(RunTable1Job(o, Table1JobCount()).ok());
}

}  // namespace
}  // namespace plugtherm::sim::experiment
