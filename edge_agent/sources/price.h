// The electricity price as the home's price sensor says: Home Assistant's Nord Pool (or
// Energi Data Service) sensor through mqtt_statestream, or any JSON with the price now and,
// where the source gives them, today's and tomorrow's 24 hourly prices from local midnight (the
// sensor's `today` and `tomorrow` attributes). Every price passes the tariff's one rule
// (core/tariff/tariff.h: a number in kLowestEurKwh..kHighestEurKwh EUR/kWh); a payload with a
// bad one is refused whole, naming the field and the hour.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/util/clock.h"
#include "core/util/status.h"

namespace plugtherm::edge {

struct PriceConfig {
  std::string topic;           // [price] topic; empty: no price sensor
  std::string field;           // the price now, EUR/kWh (a.b for nested); empty: the payload itself
  std::string today_field;     // 24 hourly prices from today's local midnight; empty: none
  std::string tomorrow_field;  // tomorrow's, once published (an empty array or null until then)
  double max_age_s = 0;        // the price now, this old, is unknown; 0: it holds until the next
};

class PriceState {
 public:
  // A message received at `local_s` (the agent's local time: the day its arrays belong to).
  Status Offer(const std::string& payload, const PriceConfig& config, LocalSeconds local_s);
  // The price now; nullopt without a message, or older than max_age_s.
  std::optional<double> Now(LocalSeconds local_s, double max_age_s) const;
  // The hourly prices from the hour of `local_s` on, as far as the arrays reach (at most 24):
  // a day after the message, its `tomorrow` is today.
  std::vector<double> Ahead(LocalSeconds local_s) const;

 private:
  std::optional<double> now_;
  LocalSeconds at_s_ = 0;
  int64_t day_ = 0;  // local day (days since the epoch) of the message
  std::vector<double> today_, tomorrow_;
};

}  // namespace plugtherm::edge
