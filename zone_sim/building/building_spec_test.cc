#include "zone_sim/building/building_spec.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace plugtherm::sim::building {
namespace {

const std::string kBuildings = std::string(PLUGTHERM_TEST_DATA_DIR) + "/buildings/";

std::string WriteTemp(const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("plugtherm_spec_" + std::to_string(getpid()) + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(BuildingSpec, Bestest600MatchesTheSpecConductances) {
  auto s = LoadBuildingSpec(kBuildings + "bestest600.toml");
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  const thermal::Iso13790Params p = s->ToIso13790();
  // shared/data/bestest/case600.json: UA walls 26.598, roof 13.237, floor 1.867, windows
  // 25.184, infiltration 18.555 W/K.
  EXPECT_NEAR(s->OpaqueUa(), 26.598 + 13.237 + 1.867, 0.05);
  EXPECT_NEAR(p.h_tr_w_w_k, 25.184, 0.02);  // 2.1 W/m2K rounded from 2.0986
  EXPECT_NEAR(p.h_ve_w_k, 18.555, 0.01);
  EXPECT_NEAR(p.h_tr_ms_w_k, 1246.43, 0.1);
  EXPECT_NEAR(p.h_tr_em_w_k, 43.141, 0.1);
  ASSERT_EQ(s->windows.size(), 1u);
  EXPECT_NEAR(s->windows[0].ShgcAt(0), 0.769, 1e-9);
  EXPECT_NEAR(s->windows[0].ShgcAt(65), (0.651 + 0.509) / 2, 1e-9);
}

TEST(BuildingSpec, AllShippedBuildingsLoad) {
  for (const char* name : {"bestest600.toml", "bestest900.toml", "athens_office.toml"}) {
    auto s = LoadBuildingSpec(kBuildings + name);
    EXPECT_TRUE(s.ok()) << name << ": " << s.status().ToString();
  }
}

TEST(BuildingSpec, UnknownKeyIsNamed) {
  std::string text = Read(kBuildings + "bestest600.toml");
  text.replace(text.find("infiltration_ach"), 16, "infiltration_acph");
  auto s = LoadBuildingSpec(WriteTemp(text));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("unknown key building.infiltration_acph"), std::string::npos) << s.status().message();
}

TEST(BuildingSpec, OutOfRangeValueIsNamed) {
  std::string text = Read(kBuildings + "athens_office.toml");
  text.replace(text.find("heating_capacity_w = 3500.0"), 27, "heating_capacity_w = -5.0");
  auto s = LoadBuildingSpec(WriteTemp(text));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("hvac.heating_capacity_w = -5 is outside"), std::string::npos) << s.status().message();
}

// Values each key's range allowed but the simulation turned into NaN or undefined behaviour.
TEST(BuildingSpec, ValuesThatGaveGarbageAreRefusedByName) {
  const std::string office = Read(kBuildings + "athens_office.toml");
  const struct { const char* from; const char* to; const char* named; } cases[] = {
      {"infiltration_ach = 0.7", "infiltration_ach = 0", "infiltration_ach = 0 outside"},
      {"min_cop = 1.0", "min_cop = 8.0", "hvac.max_cop = 6 outside 8..20"},
      {"comfort_winter_low_c = 20.0", "comfort_winter_low_c = 25.0", "comfort_winter_high_c = 24 outside"},
      {"comfort_summer_high_c = 26.0", "comfort_summer_high_c = 22.0", "comfort_summer_high_c = 22 outside"},
      {"shgc = [0.45,", "shgc = [1.5,", "window[0].shgc[0] = 1.5 outside 0..1"},
      {"80.0, 90.0]", "80.0, 95.0]", "shgc_angle_deg[6] = 95 outside 0..90"},
      {"mass_area_m2 = 75.0", "mass_area_m2 = 0.5", "h_tr_em is not positive"},
  };
  for (const auto& c : cases) {
    std::string text = office;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, std::string(c.from).size(), c.to);
    auto s = LoadBuildingSpec(WriteTemp(text));
    ASSERT_FALSE(s.ok()) << c.to;
    EXPECT_NE(s.status().message().find(c.named), std::string::npos) << c.to << ": " << s.status().message();
  }
}

TEST(BuildingSpec, SyntaxErrorNamesTheLine) {
  auto s = LoadBuildingSpec(WriteTemp("name = \"x\"\nfloor_area_m2 = = 3\n"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("line 2"), std::string::npos) << s.status().message();
}

TEST(HeatPump, CopFallsAsTheLiftGrows) {
  auto s = LoadBuildingSpec(kBuildings + "athens_office.toml");
  ASSERT_TRUE(s.ok());
  EXPECT_GT(s->hvac.HeatingCop(10), s->hvac.HeatingCop(0));
  EXPECT_GT(s->hvac.CoolingCop(25), s->hvac.CoolingCop(35));
  EXPECT_NEAR(s->hvac.HeatingCop(7), 0.35 * 308.15 / 28.0, 1e-9);
}

}  // namespace
}  // namespace plugtherm::sim::building
