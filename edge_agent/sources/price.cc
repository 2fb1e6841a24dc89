#include "edge_agent/sources/price.h"

#include <cmath>
#include <fmt/format.h>

#include "core/tariff/tariff.h"
#include "edge_agent/sources/reading_source.h"

namespace plugtherm::edge {
namespace {

bool IsPrice(const nlohmann::json& v) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= tariff::kLowestEurKwh &&
         v.get<double>() <= tariff::kHighestEurKwh;
}

std::string Refusal(const std::string& what) {
  return fmt::format("{} is not a price in {}..{} EUR/kWh", what, tariff::kLowestEurKwh, tariff::kHighestEurKwh);
}

// 24 hourly prices at `field`; an absent field, null or an empty array: none yet.
Result<std::vector<double>> HourlyPrices(const std::string& payload, const std::string& field) {
  if (field.empty()) return std::vector<double>{};
  auto value = ValueAtField(payload, field);
  if (!value.ok() || value->is_null() || (value->is_array() && value->empty())) return std::vector<double>{};
  if (!value->is_array() || value->size() != 24)
    return Status::InvalidArgument(fmt::format("'{}' is not an array of 24 hourly prices", field));
  std::vector<double> prices;
  for (size_t h = 0; h < 24; ++h) {
    if (!IsPrice((*value)[h])) return Status::InvalidArgument(Refusal(fmt::format("'{}' hour {}", field, h)));
    prices.push_back((*value)[h].get<double>());
  }
  return prices;
}

int64_t LocalDay(LocalSeconds t) { return t >= 0 ? t / 86400 : -((-t + 86399) / 86400); }

}  // namespace

Status PriceState::Offer(const std::string& payload, const PriceConfig& config, LocalSeconds local_s) {
  auto now = NumberAtField(payload, config.field);
  if (!now.ok()) return now.status();
  if (!IsPrice(nlohmann::json(*now))) return Status::InvalidArgument(Refusal(fmt::format("{}", *now)));
  auto today = HourlyPrices(payload, config.today_field);
  if (!today.ok()) return today.status();
  auto tomorrow = HourlyPrices(payload, config.tomorrow_field);
  if (!tomorrow.ok()) return tomorrow.status();
  now_ = *now;
  at_s_ = local_s;
  day_ = LocalDay(local_s);
  today_ = std::move(today).value();
  tomorrow_ = std::move(tomorrow).value();
  return Status::Ok();
}

std::optional<double> PriceState::Now(LocalSeconds local_s, double max_age_s) const {
  if (max_age_s > 0 && static_cast<double>(local_s - at_s_) > max_age_s) return std::nullopt;
  return now_;
}

std::vector<double> PriceState::Ahead(LocalSeconds local_s) const {
  std::vector<double> hours = today_;  // from the message's midnight
  if (hours.size() == 24) hours.insert(hours.end(), tomorrow_.begin(), tomorrow_.end());
  const int64_t from = (LocalDay(local_s) - day_) * 24 + (local_s - LocalDay(local_s) * 86400) / 3600;
  std::vector<double> ahead;
  for (int64_t h = std::max<int64_t>(from, 0); h < static_cast<int64_t>(hours.size()) && ahead.size() < 24; ++h)
    ahead.push_back(hours[static_cast<size_t>(h)]);
  return from < 0 ? std::vector<double>{} : ahead;
}

}  // namespace plugtherm::edge
