// What the simulator asks of a controller each 10-minute step, and what it reports back.
// Controllers see only what a thermostat would measure (Observation); the oracle alone also
// reads the simulator's own state and the coming weather through StepContext.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/control/decision_cycle.h"
#include "core/tariff/tariff.h"
#include "zone_sim/zone/drivers.h"
#include "zone_sim/zone/zone.h"

namespace plugtherm::sim::controllers {

struct StepContext {
  int64_t step = 0;             // index into drivers
  LocalSeconds now = 0;         // local civil time of the step's start
  bool occupied = false;
  // In the config's precondition_hours before occupancy: a baseline heats (cools) to its
  // occupied set-point, as a user sets a start time; comfort is not scored yet.
  bool warm_up = false;
  control::Observation observation;
  const zone::Zone* zone = nullptr;
  const zone::Drivers* drivers = nullptr;
  const std::vector<int>* people = nullptr;  // per step, the whole run
  // A person holds this set-point by hand (sim::occupants): controllers with a manual path obey
  // it as they obey a Home Assistant target.
  std::optional<double> manual_setpoint_c;
  // Seconds the heat pump ran during the step before (zone::ZoneStepResult::running_s): what a
  // house without an energy meter tells its thermostat instead (run --no-energy-meter).
  double device_running_s = 0;
  // The run's tariff (null: none, J's energy term is kWh): the oracle plans with the prices ahead.
  const tariff::Tariff* tariff = nullptr;
};

struct ControllerCommand {
  zone::HvacCommand hvac;
  double setpoint_c = 0;  // for reports; NaN when off
  control::SetpointSource source = control::SetpointSource::kPolicy;
  double td_error = 0;    // NaN when none
  double epsilon = 0;
};

struct ControllerStats {
  int64_t retrains = 0;
  int64_t terminal_events = 0;
  double msatd = 0;  // mean squared TD error
  double preference = 0;  // the occupants' preference it learnt (control/occupant_preference.h)
};

class ZoneController {
 public:
  virtual ~ZoneController() = default;
  virtual ControllerCommand Decide(const StepContext& ctx) = 0;
  virtual ControllerStats stats() const { return {}; }
  // A step in two halves, so that controllers in other processes decide all zones at once:
  // the simulator submits every zone's context, then collects every command. In-process
  // controllers decide at Submit.
  virtual void Submit(const StepContext& ctx) { pending_ = Decide(ctx); }
  virtual ControllerCommand Collect() { return pending_; }

 private:
  ControllerCommand pending_;
};

}  // namespace plugtherm::sim::controllers
