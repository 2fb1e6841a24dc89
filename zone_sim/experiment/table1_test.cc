#include "zone_sim/experiment/table1.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace plugtherm::sim::experiment
