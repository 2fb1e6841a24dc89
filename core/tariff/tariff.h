// What a kWh of electricity costs, and when: a flat price, or a time-of-use or spot tariff read
// from a CSV such as BOPTEST's prices.csv (time in seconds from 1 January 00:00, one or more
// price columns in EUR/kWh). Each row's price holds until the next row's time; the year repeats.
// The simulator bills every step with it, and so can an agent that reads its tariff from a file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/util/status.h"

namespace plugtherm::tariff {

// The price a run is billed at when it is given no tariff: a typical European household's.
inline constexpr double kDefaultFlatEurKwh = 0.25;
// Prices outside this band are refused as a mistake of units (EUR/MWh, cents).
inline constexpr double kLowestEurKwh = -10, kHighestEurKwh = 10;

class Tariff {
 public:
  static Tariff Flat(double eur_kwh, std::string source);
  // `spec` is FILE or FILE:COLUMN; without COLUMN the file must hold exactly one price column.
  // Refused, naming the file, line and column: no `time` column, times not starting at 0 or
  // not increasing, a price not a number or outside [kLowestEurKwh, kHighestEurKwh].
  static Result<Tariff> Load(const std::string& spec);

  // The mean price over [second_of_year, second_of_year + seconds), weighted by time: a step
  // that straddles a change pays each price for its share.
  double MeanEurKwh(int64_t second_of_year, int64_t seconds) const;
  // "flat 0.25 EUR/kWh (no tariff given)", or "FILE:COLUMN".
  const std::string& source() const { return source_; }
  bool flat() const { return times_s_.size() == 1; }

 private:
  Tariff(std::vector<int64_t> times_s, std::vector<double> prices, std::string source)
      : times_s_(std::move(times_s)), prices_(std::move(prices)), source_(std::move(source)) {}
  // Integral of the price from the year's start to `second_of_year` (in 0..one year), EUR s/kWh.
  double PriceSeconds(int64_t second_of_year) const;

  std::vector<int64_t> times_s_;  // from 0, increasing
  std::vector<double> prices_;
  std::vector<double> cumulative_;  // PriceSeconds at each of times_s_
  std::string source_;
};

// What a run was billed at: the tariff's source, or the flat default when `t` is null.
std::string BillingSource(const Tariff* t);

}  // namespace plugtherm::tariff
