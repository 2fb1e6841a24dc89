#include "zone_sim/experiment/report.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

namespace plugtherm::sim::experiment {
namespace {

TEST(Report, JsonNeverHoldsNaNOrInf) {
  EXPECT_TRUE(CheckFinite({{"energy_kwh", 1.5}, {"per_zone", {{{"pmv", 0.2}}}}}).ok());
  Status s = CheckFinite({{"energy_kwh", 1.5}, {"per_zone", {{{"mean_abs_pmv", std::nan("")}}}}});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/per_zone/0/mean_abs_pmv is nan"), std::string::npos) << s.message();
  EXPECT_FALSE(CheckFinite({{"t_min_c", -INFINITY}}).ok());

  const std::string path = (std::filesystem::temp_directory_path() / "plugtherm_report_nan.json").string();
  std::filesystem::remove(path);
  EXPECT_FALSE(WriteJson(path, {{"tradeoff", std::nan("")}}).ok());
  EXPECT_FALSE(std::filesystem::exists(path));  // nothing written
  EXPECT_TRUE(WriteJson(path, {{"tradeoff", 0.5}}).ok());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace plugtherm::sim::experiment
