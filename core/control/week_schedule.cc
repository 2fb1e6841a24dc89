#include "core/control/week_schedule.h"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <optional>
#include <vector>

namespace plugtherm::control {
namespace {

constexpr const char* kDayNames[7] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
constexpr uint32_t kAllHours = (1u << 24) - 1;

uint32_t Span(int from_hour, int until_hour) {
  from_hour = std::clamp(from_hour, 0, 24);
  until_hour = std::clamp(until_hour, 0, 24);
  if (until_hour <= from_hour) return 0;
  const uint32_t below_until = until_hour == 24 ? kAllHours : (1u << until_hour) - 1;
  return below_until & ~((1u << from_hour) - 1);
}

std::vector<std::string_view> Split(std::string_view text, char by) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  for (size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == by) {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

std::vector<std::string_view> Words(std::string_view text) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  return words;
}

std::string Lower(std::string_view word) {
  std::string lower(word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

std::optional<int> DayIndex(std::string_view word) {
  const std::string lower = Lower(word);
  for (int d = 0; d < 7; ++d)
    if (lower == kDayNames[d]) return d;
  return std::nullopt;
}

// "mon", "mon-fri", "sat,sun", "daily": a bit per day.
Result<uint8_t> ParseDays(std::string_view word) {
  if (Lower(word) == "daily") return uint8_t{0x7f};
  uint8_t days = 0;
  for (std::string_view item : Split(word, ',')) {
    const std::vector<std::string_view> ends = Split(item, '-');
    std::optional<int> first = ends.size() <= 2 ? DayIndex(ends.front()) : std::nullopt;
    std::optional<int> last = ends.size() == 2 ? DayIndex(ends.back()) : first;
    if (!first || !last)
      return Status::InvalidArgument(fmt::format("'{}' is not a day (mon..sun), a range of days or 'daily'", item));
    for (int d = *first;; d = (d + 1) % 7) {
      days |= static_cast<uint8_t>(1u << d);
      if (d == *last) break;
    }
  }
  return days;
}

Result<int> ParseHour(std::string_view text) {
  if (text.empty() || text.size() > 2 || !std::all_of(text.begin(), text.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return Status::InvalidArgument("");
  const int hour = std::stoi(std::string(text));
  if (hour > 24) return Status::InvalidArgument("");
  return hour;
}

// "06-21": the hours [6, 21).
Result<uint32_t> ParseSpan(std::string_view word) {
  const std::vector<std::string_view> ends = Split(word, '-');
  auto from = ends.size() == 2 ? ParseHour(ends[0]) : Result<int>(Status::InvalidArgument(""));
  auto until = ends.size() == 2 ? ParseHour(ends[1]) : Result<int>(Status::InvalidArgument(""));
  if (!from.ok() || !until.ok() || *until <= *from)
    return Status::InvalidArgument(fmt::format("'{}' is not an hour span FROM-UNTIL with 0 <= FROM < UNTIL <= 24", word));
  return Span(*from, *until);
}

std::string SpansText(uint32_t hours) {
  std::string out;
  for (int h = 0; h < 24;) {
    if (!(hours >> h & 1u)) {
      ++h;
      continue;
    }
    int end = h;
    while (end < 24 && (hours >> end & 1u)) ++end;
    out += fmt::format("{}{:02}-{:02}", out.empty() ? "" : " ", h, end);
    h = end;
  }
  return out;
}

}  // namespace

WeekSchedule WeekSchedule::EveryDay(int from_hour, int until_hour) {
  WeekSchedule s;
  s.days_.fill(Span(from_hour, until_hour));
  return s;
}

Result<WeekSchedule> WeekSchedule::Parse(std::string_view text) {
  WeekSchedule s;
  for (std::string_view entry : Split(text, ';')) {
    const std::vector<std::string_view> words = Words(entry);
    if (words.empty()) continue;
    auto days = ParseDays(words.front());
    if (!days.ok()) return Status::InvalidArgument(fmt::format("occupancy '{}': {}", text, days.status().message()));
    if (words.size() == 1)
      return Status::InvalidArgument(fmt::format("occupancy '{}': '{}' has no hour span (e.g. 06-21)", text, words.front()));
    uint32_t hours = 0;
    for (size_t i = 1; i < words.size(); ++i) {
      auto span = ParseSpan(words[i]);
      if (!span.ok()) return Status::InvalidArgument(fmt::format("occupancy '{}': {}", text, span.status().message()));
      hours |= *span;
    }
    for (int d = 0; d < 7; ++d)
      if (*days >> d & 1u) s.days_[static_cast<size_t>(d)] |= hours;
  }
  if (s.OccupiedHoursPerWeek() == 0)
    return Status::InvalidArgument(fmt::format("occupancy '{}': no occupied hour (write e.g. 'daily 06-21' or 'mon-fri 08-18')", text));
  return s;
}

int WeekSchedule::WeekHour(LocalSeconds t) {
  const int64_t days = t >= 0 ? t / 86400 : -((-t + 86399) / 86400);
  const int64_t weekday = ((days + 3) % 7 + 7) % 7;  // 1 January 1970 was a Thursday
  return static_cast<int>(weekday * 24 + (t - days * 86400) / 3600);
}

bool WeekSchedule::HourOfWeek(int week_hour) const {
  const int h = ((week_hour % kHoursPerWeek) + kHoursPerWeek) % kHoursPerWeek;
  return days_[static_cast<size_t>(h / 24)] >> (h % 24) & 1u;
}

bool WeekSchedule::IsLeadUp(LocalSeconds t, int hours) const {
  const int now = WeekHour(t);
  if (HourOfWeek(now)) return false;
  for (int ahead = 1; ahead <= hours; ++ahead)
    if (HourOfWeek(now + ahead)) return true;
  return false;
}

bool WeekSchedule::IsFirstHour(LocalSeconds t) const {
  const int now = WeekHour(t);
  return HourOfWeek(now) && !HourOfWeek(now - 1);
}

LocalSeconds WeekSchedule::NextPeriodStart(LocalSeconds t) const {
  const int now = WeekHour(t);
  const LocalSeconds hour_start = t - (((t % 3600) + 3600) % 3600);
  for (int ahead = 1; ahead <= kHoursPerWeek; ++ahead)
    if (HourOfWeek(now + ahead) && !HourOfWeek(now + ahead - 1)) return hour_start + static_cast<LocalSeconds>(ahead) * 3600;
  return -1;
}

int WeekSchedule::OccupiedHoursPerWeek() const {
  int n = 0;
  for (uint32_t hours : days_)
    for (int h = 0; h < 24; ++h) n += static_cast<int>(hours >> h & 1u);
  return n;
}

std::string WeekSchedule::ToString() const {
  if (std::all_of(days_.begin(), days_.end(), [&](uint32_t h) { return h == days_[0]; }))
    return days_[0] == 0 ? "" : "daily " + SpansText(days_[0]);
  std::string out;
  for (int d = 0; d < 7;) {
    int end = d;
    while (end + 1 < 7 && days_[static_cast<size_t>(end + 1)] == days_[static_cast<size_t>(d)]) ++end;
    if (days_[static_cast<size_t>(d)] != 0) {
      const std::string days = end == d ? kDayNames[d] : fmt::format("{}-{}", kDayNames[d], kDayNames[end]);
      out += fmt::format("{}{} {}", out.empty() ? "" : "; ", days, SpansText(days_[static_cast<size_t>(d)]));
    }
    d = end + 1;
  }
  return out;
}

}  // namespace plugtherm::control
