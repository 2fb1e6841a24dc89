// EnergyPlus Weather (EPW) files: 8 header lines, then 8760 hourly rows.
//
// ReadEpw accepts the typical-year files in zone_sim/data/weather/ and refuses a malformed file
// with a Corruption status that names the file, the line and the field at fault ("x.epw line
// 42 field 7 (dry bulb): 'abc' is not a number"). Missing-value codes (99.9 C, 999999 Pa, 9999
// Wh/m2, ...) are errors too: the simulator never runs on invented weather.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "core/util/status.h"

namespace plugtherm::sim::weather {

struct EpwLocation {
  std::string city;
  std::string country;
  double latitude_deg = 0;    // north positive
  double longitude_deg = 0;   // east positive
  double time_zone_h = 0;     // offset of local standard time from UTC
  double elevation_m = 0;
};

struct EpwHour {
  int month = 1, day = 1, hour = 1;  // hour 1..24: the value at (or the total up to) its end
  double dry_bulb_c = 0;
  double dew_point_c = 0;
  double relative_humidity_pct = 0;
  double pressure_pa = 101325;
  double horizontal_ir_wh_m2 = 0;
  double ghi_wh_m2 = 0;  // global horizontal
  double dni_wh_m2 = 0;  // direct normal
  double dhi_wh_m2 = 0;  // diffuse horizontal
  double wind_direction_deg = 0;
  double wind_speed_m_s = 0;
};

struct EpwFile {
  std::string name;
  EpwLocation location;
  std::vector<EpwHour> hours;  // 8760, from 1 Jan 01:00 to 31 Dec 24:00
};

Result<EpwFile> ReadEpw(const std::string& path);
// `name` is used in error messages.
Result<EpwFile> ParseEpw(std::istream& in, const std::string& name);

}  // namespace plugtherm::sim::weather
