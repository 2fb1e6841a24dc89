#include "core/tariff/tariff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace plugtherm::tariff {
namespace {

constexpr int64_t kYearSeconds = 365LL * 86400;

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    if (!cell.empty() && cell.back() == '\r') cell.pop_back();
    cells.push_back(cell);
  }
  return cells;
}

bool ParseNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// The price column of `header` named `column`, or its only price column when `column` is empty.
Result<size_t> PriceColumn(const std::vector<std::string>& header, size_t time_col, const std::string& column,
                           const std::string& file) {
  if (!column.empty()) {
    auto it = std::find(header.begin(), header.end(), column);
    if (it == header.end()) return Status::InvalidArgument(fmt::format("tariff {}: no column '{}'", file, column));
    return static_cast<size_t>(it - header.begin());
  }
  if (header.size() != 2)
    return Status::InvalidArgument(fmt::format("tariff {}: {} price columns; name one as {}:COLUMN", file, header.size() - 1, file));
  return time_col == 0 ? size_t{1} : size_t{0};
}

}  // namespace

std::string BillingSource(const Tariff* t) {
  return t != nullptr ? t->source() : fmt::format("flat {:g} EUR/kWh (no tariff given)", kDefaultFlatEurKwh);
}

Tariff Tariff::Flat(double eur_kwh, std::string source) {
  Tariff t({0}, {eur_kwh}, std::move(source));
  t.cumulative_ = {0};
  return t;
}

Result<Tariff> Tariff::Load(const std::string& spec) {
  const size_t colon = spec.rfind(':');
  const std::string file = colon == std::string::npos ? spec : spec.substr(0, colon);
  const std::string column = colon == std::string::npos ? "" : spec.substr(colon + 1);
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return Status::IoError(fmt::format("tariff {}: cannot read", file));
  const std::vector<std::string> header = SplitCsv(line);
  auto time_it = std::find(header.begin(), header.end(), "time");
  if (time_it == header.end()) return Status::InvalidArgument(fmt::format("tariff {}: no 'time' column", file));
  const size_t time_col = static_cast<size_t>(time_it - header.begin());
  auto price_col = PriceColumn(header, time_col, column, file);
  if (!price_col.ok()) return price_col.status();
  std::vector<int64_t> times;
  std::vector<double> prices;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = SplitCsv(line);
    double t = 0, p = 0;
    if (cells.size() != header.size() || !ParseNumber(cells[time_col], t) || t != std::floor(t))
      return Status::InvalidArgument(fmt::format("tariff {} line {}: time is not a whole number of seconds", file, n));
    if (!ParseNumber(cells[*price_col], p) || p < kLowestEurKwh || p > kHighestEurKwh)
      return Status::InvalidArgument(fmt::format("tariff {} line {} column {}: price is not a number in [{}, {}] EUR/kWh", file,
                                                 n, header[*price_col], kLowestEurKwh, kHighestEurKwh));
    if (times.empty() ? t != 0 : t <= static_cast<double>(times.back()))
      return Status::InvalidArgument(fmt::format("tariff {} line {}: times must start at 0 and increase", file, n));
    if (t >= static_cast<double>(kYearSeconds)) break;  // the year's end mark (BOPTEST writes one)
    times.push_back(static_cast<int64_t>(t));
    prices.push_back(p);
  }
  if (times.empty()) return Status::InvalidArgument(fmt::format("tariff {}: no prices", file));
  Tariff tariff(std::move(times), std::move(prices), file + ":" + header[*price_col]);
  tariff.cumulative_.assign(tariff.times_s_.size(), 0);
  for (size_t i = 1; i < tariff.times_s_.size(); ++i)
    tariff.cumulative_[i] = tariff.cumulative_[i - 1] +
                            tariff.prices_[i - 1] * static_cast<double>(tariff.times_s_[i] - tariff.times_s_[i - 1]);
  return tariff;
}

double Tariff::PriceSeconds(int64_t second_of_year) const {
  const size_t i = static_cast<size_t>(std::upper_bound(times_s_.begin(), times_s_.end(), second_of_year) - times_s_.begin()) - 1;
  return cumulative_[i] + prices_[i] * static_cast<double>(second_of_year - times_s_[i]);
}

double Tariff::MeanEurKwh(int64_t second_of_year, int64_t seconds) const {
  if (flat()) return prices_[0];
  if (seconds <= 0) seconds = 1;  // the price at that second
  const double year_total = PriceSeconds(kYearSeconds);
  // Whole years and the wrap past 31 December: the integral over [a, b) from the year's start.
  auto integral_to = [&](int64_t t) {
    const int64_t years = t >= 0 ? t / kYearSeconds : (t - kYearSeconds + 1) / kYearSeconds;
    return static_cast<double>(years) * year_total + PriceSeconds(t - years * kYearSeconds);
  };
  return (integral_to(second_of_year + seconds) - integral_to(second_of_year)) / static_cast<double>(seconds);
}

}  // namespace plugtherm::tariff
