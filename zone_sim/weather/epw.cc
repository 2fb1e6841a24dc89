#include "zone_sim/weather/epw.h"

#include <charconv>
#include <fmt/format.h>
#include <fstream>

namespace plugtherm::sim::weather {
namespace {

constexpr int kHeaderLines = 8;
constexpr int kHoursPerYear = 8760;
constexpr int kDaysInMonth[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

std::vector<std::string_view> SplitCsv(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

class RowParser {
 public:
  RowParser(const std::string& file, int line, const std::vector<std::string_view>& fields)
      : file_(file), line_(line), fields_(fields) {}

  // Field `column` (1-based, as the EPW documentation numbers them) within [lo, hi].
  bool Number(int column, const char* what, double lo, double hi, double& out) {
    const std::string_view text = Trim(fields_[static_cast<size_t>(column - 1)]);
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
      Fail(column, what, fmt::format("'{}' is not a number", text));
      return false;
    }
    if (!(v >= lo && v <= hi)) {
      Fail(column, what, fmt::format("{} is outside {}..{} (missing-value code or corrupt row)", text, lo, hi));
      return false;
    }
    out = v;
    return true;
  }
  void Fail(int column, const char* what, const std::string& why) {
    error_ = Status::Corruption(fmt::format("{} line {} field {} ({}): {}", file_, line_, column, what, why));
  }
  const Status& error() const { return error_; }

 private:
  const std::string& file_;
  int line_;
  const std::vector<std::string_view>& fields_;
  Status error_;
};

Status ParseLocation(const std::string& line, const std::string& name, EpwLocation& loc) {
  const auto f = SplitCsv(line);
  if (f.size() < 10 || Trim(f[0]) != "LOCATION")
    return Status::Corruption(fmt::format("{} line 1: expected 'LOCATION' with 10 fields", name));
  loc.city = std::string(Trim(f[1]));
  loc.country = std::string(Trim(f[3]));
  RowParser p(name, 1, f);
  if (!p.Number(7, "latitude", -90, 90, loc.latitude_deg) || !p.Number(8, "longitude", -180, 180, loc.longitude_deg) ||
      !p.Number(9, "time zone", -12, 14, loc.time_zone_h) || !p.Number(10, "elevation", -1000, 9999, loc.elevation_m))
    return p.error();
  return Status::Ok();
}

Status ParseHour(const std::string& line, int line_no, const std::string& name, EpwHour& h) {
  const auto f = SplitCsv(line);
  if (f.size() < 22)
    return Status::Corruption(fmt::format("{} line {}: {} fields, at least 22 expected", name, line_no, f.size()));
  RowParser p(name, line_no, f);
  double month, day, hour;
  if (!p.Number(2, "month", 1, 12, month) || !p.Number(3, "day", 1, 31, day) || !p.Number(4, "hour", 1, 24, hour) ||
      !p.Number(7, "dry bulb temperature", -70, 70, h.dry_bulb_c) ||
      !p.Number(8, "dew point temperature", -70, 70, h.dew_point_c) ||
      !p.Number(9, "relative humidity", 0, 110, h.relative_humidity_pct) ||
      !p.Number(10, "station pressure", 31000, 120000, h.pressure_pa) ||
      !p.Number(13, "horizontal infrared radiation", 0, 1000, h.horizontal_ir_wh_m2) ||
      !p.Number(14, "global horizontal radiation", 0, 1500, h.ghi_wh_m2) ||
      !p.Number(15, "direct normal radiation", 0, 1500, h.dni_wh_m2) ||
      !p.Number(16, "diffuse horizontal radiation", 0, 1000, h.dhi_wh_m2) ||
      !p.Number(21, "wind direction", 0, 360, h.wind_direction_deg) ||
      !p.Number(22, "wind speed", 0, 40, h.wind_speed_m_s))
    return p.error();
  // Air cannot hold more water than saturates it: dew point above dry bulb is a broken row
  // (0.1 K of slack for the files' rounding to one decimal).
  if (h.dew_point_c > h.dry_bulb_c + 0.1)
    return Status::Corruption(fmt::format("{} line {} field 8 (dew point temperature): {} C is above the dry bulb {} C",
                                          name, line_no, h.dew_point_c, h.dry_bulb_c));
  h.month = static_cast<int>(month);
  h.day = static_cast<int>(day);
  h.hour = static_cast<int>(hour);
  if (h.day > kDaysInMonth[h.month - 1])
    return Status::Corruption(fmt::format("{} line {} field 3 (day): {}/{} does not exist in a 365-day year", name,
                                          line_no, h.month, h.day));
  return Status::Ok();
}

// Row i (0-based) must be hour (i % 24) + 1 of the (i / 24)-th day of the year.
Status CheckSequence(const EpwHour& h, int index, int line_no, const std::string& name) {
  int day_of_year = index / 24, month = 0;
  while (day_of_year >= kDaysInMonth[month]) day_of_year -= kDaysInMonth[month++];
  if (h.month != month + 1 || h.day != day_of_year + 1 || h.hour != index % 24 + 1)
    return Status::Corruption(fmt::format("{} line {}: row is {}/{} hour {}, expected {}/{} hour {}", name, line_no,
                                          h.month, h.day, h.hour, month + 1, day_of_year + 1, index % 24 + 1));
  return Status::Ok();
}

}  // namespace

Result<EpwFile> ParseEpw(std::istream& in, const std::string& name) {
  EpwFile epw;
  epw.name = name;
  std::string line;
  int line_no = 0;
  while (line_no < kHeaderLines) {
    if (!std::getline(in, line)) return Status::Corruption(fmt::format("{}: header ends at line {}", name, line_no));
    ++line_no;
    if (line_no == 1) {
      if (Status s = ParseLocation(line, name, epw.location); !s.ok()) return s;
    }
  }
  epw.hours.reserve(kHoursPerYear);
  while (std::getline(in, line)) {
    ++line_no;
    if (Trim(line).empty()) continue;
    if (static_cast<int>(epw.hours.size()) == kHoursPerYear)
      return Status::Corruption(fmt::format("{} line {}: more than {} data rows (leap-year files are not supported)",
                                            name, line_no, kHoursPerYear));
    EpwHour h;
    if (Status s = ParseHour(line, line_no, name, h); !s.ok()) return s;
    if (Status s = CheckSequence(h, static_cast<int>(epw.hours.size()), line_no, name); !s.ok()) return s;
    epw.hours.push_back(h);
  }
  if (static_cast<int>(epw.hours.size()) != kHoursPerYear)
    return Status::Corruption(fmt::format("{}: {} data rows, expected {}", name, epw.hours.size(), kHoursPerYear));
  return epw;
}

Result<EpwFile> ReadEpw(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError(fmt::format("cannot open weather file {}", path));
  return ParseEpw(in, path);
}

}  // namespace plugtherm::sim::weather
