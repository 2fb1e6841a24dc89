#include "zone_sim/experiment/compare_report.h"

#include <cmath>
#include <gtest/gtest.h>

namespace plugtherm::sim::experiment {
namespace {

// A cell with no admissible fixed set-point (BESTEST 600 in Denver's winter): its best-fixed J
// and every ratio to it are missing, which neither report may print as NaN.
CompareResult NoAdmissibleFixed() {
  CompareCell cell;
  cell.tradeoff = 0.5;
  cell.best_fixed_j = NAN;
  cell.schedule_j = 1.036;
  cell.oracle_j = 0.789;
  ControllerRow nfq;
  nfq.controller = "nfq";
  nfq.j = {{0.838}, 0.838, 0.837, 0.839};
  cell.rows.push_back(nfq);
  CompareResult r;
  r.cells.push_back(cell);
  r.seeds = {1};
  return r;
}

TEST(CompareReport, MarkdownSaysWhatIsMissingInsteadOfNaN) {
  const std::string md = CompareToMarkdown(NoAdmissibleFixed());
  EXPECT_EQ(md.find("nan"), std::string::npos) << md;
  EXPECT_EQ(md.find("inf"), std::string::npos) << md;
  EXPECT_NE(md.find("best admissible fixed none J n/a"), std::string::npos) << md;
  EXPECT_NE(md.find("| nfq | 0.838 (0.837..0.839) | n/a |"), std::string::npos) << md;
}

TEST(CompareReport, JsonHoldsNullForWhatIsMissing) {
  const nlohmann::json j = CompareToJson(NoAdmissibleFixed());
  EXPECT_TRUE(j["cells"][0]["best_fixed_j"].is_null());
  EXPECT_TRUE(j["cells"][0]["nfq_j_over_best_fixed"].is_null());
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
}

}  // namespace
}  // namespace plugtherm::sim::experiment
