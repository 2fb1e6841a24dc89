#include "zone_sim/controllers/controller_factory.h"

#include <charconv>
#include <fmt/format.h>

#include "zone_sim/controllers/nfq_zone_controller.h"
#include "zone_sim/controllers/oracle_controller.h"
#include "zone_sim/controllers/rule_based.h"

namespace plugtherm::sim::controllers {

Result<ControllerSpec> ParseControllerSpec(const std::string& text) {
  ControllerSpec s;
  s.text = text;
  if (text == "schedule") { s.kind = ControllerSpec::Kind::kSchedule; return s; }
  if (control::ParseControllerVariant(text).ok()) {
    s.kind = ControllerSpec::Kind::kNfq;
    s.variant = *control::ParseControllerVariant(text);
    return s;
  }
  if (text == "oracle") { s.kind = ControllerSpec::Kind::kOracle; return s; }
  if (text.rfind("rbc:", 0) == 0) {
    const std::string v = text.substr(4);
    double c = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), c);
    if (ec == std::errc() && end == v.data() + v.size() && c >= 10 && c <= 35) {
      s.kind = ControllerSpec::Kind::kFixed;
      s.setpoint_c = c;
      return s;
    }
    return Status::InvalidArgument(fmt::format("controller '{}': the set-point must be a number of C in 10..35", text));
  }
  return Status::InvalidArgument(fmt::format("unknown controller '{}' (use rbc:C, schedule, nfq, nfq-paper, pmv-rule, nfq-network or oracle)", text));
}

Result<std::unique_ptr<ZoneController>> MakeController(const ControllerSpec& spec, const control::ControllerConfig& config,
                                                       const std::string& zone_id, const std::string& book_path) {
  switch (spec.kind) {
    case ControllerSpec::Kind::kFixed: return std::unique_ptr<ZoneController>(new FixedSetpointController(spec.setpoint_c));
    case ControllerSpec::Kind::kSchedule: return std::unique_ptr<ZoneController>(new ScheduleController(kScheduleHeatBelowC, kScheduleCoolAboveC));
    case ControllerSpec::Kind::kOracle: return std::unique_ptr<ZoneController>(new OracleController(config));
    case ControllerSpec::Kind::kNfq: {
      auto c = NfqZoneController::Create(config, zone_id, book_path);
      if (!c.ok()) return c.status();
      return std::unique_ptr<ZoneController>(std::move(c).value());
    }
  }
  return Status::Internal("controller kind");
}

}  // namespace plugtherm::sim::controllers
