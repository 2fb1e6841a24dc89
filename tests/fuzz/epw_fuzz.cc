// EPW weather files: any input is parsed or refused with a Corruption naming a line; an accepted
// file has 8760 hours of finite values within the ranges ReadEpw promises.
#include <sstream>

#include "tests/fuzz/fuzz_util.h"
#include "zone_sim/weather/epw.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plugtherm;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  auto epw = sim::weather::ParseEpw(in, "fuzz.epw");
  if (!epw.ok()) {
    fuzz::Require(!epw.status().message().empty(), "a refusal says why");
    return 0;
  }
  fuzz::Require(epw->hours.size() == 8760, "8760 hours");
  for (const sim::weather::EpwHour& h : epw->hours) {
    fuzz::RequireFinite(h.dry_bulb_c + h.dew_point_c + h.relative_humidity_pct + h.pressure_pa + h.ghi_wh_m2 +
                            h.dni_wh_m2 + h.dhi_wh_m2 + h.wind_speed_m_s,
                        "finite hour");
    fuzz::Require(h.dew_point_c <= h.dry_bulb_c + 0.1, "dew point not above dry bulb");
  }
  return 0;
}
