#include "edge_agent/home_link.h"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/dds/mqtt_house_json.h"
#include "edge_agent/home_assistant/hvac_action.h"
#include "plugtherm/version.h"

namespace plugtherm::edge {
namespace {

std::string BaseTopic(const AgentConfig& c) {
  return c.home.mqtt.base_topic.empty() ? "plugtherm/" + c.zone_id : c.home.mqtt.base_topic;
}

// The stale limit of a reading without its own: as for DDS readings, stale_periods periods.
double DefaultMaxAge(const AgentConfig& c) { return static_cast<double>(c.stale_periods) * c.controller.period_s; }

nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

Result<std::string> ReadPassword(const std::string& file) {
  if (file.empty()) return std::string();
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return Status::IoError(fmt::format("mqtt password_file {}: cannot read", file));
  return line;
}

}  // namespace

HomeLink::HomeLink(const AgentConfig& config, LogFn log)
    : config_(config),
      log_(std::move(log)),
      topics_(BaseTopic(config)),
      readings_(config.home.readings, DefaultMaxAge(config)),
      safety_(config.home.safety),
      tradeoff_(config.controller.tradeoff) {
  for (const ReadingSourceConfig& r : config.home.readings) metered_ |= r.reading == control::Reading::kEnergyKwh;
}

Status HomeLink::FillReadings(control::Observation& obs, int64_t wall_s, int64_t state_time_s) {
  Status s = readings_.Fill(obs, wall_s);
  device_now_s_ = static_cast<double>(StatesOverMqtt() ? state_time_s : wall_s);
  const double running_s = device_.TakeRunningSeconds(device_now_s_);
  last_running_s_ = running_s;
  if (!metered_ && device_.known() && config_.home.device.rated_power_w > 0)
    obs.energy_kwh = config_.home.device.rated_power_w / 1000.0 * running_s / 3600.0;
  // The device's own word on which way it ran wins over the state's (a house over MQTT).
  if (const std::optional<bool> cooling = device_.TakeDirection()) obs.cooling = cooling;
  return s;
}

HomeLink::~HomeLink() {
  // A clean stop says so; a crash leaves it to the last will.
  // A failed publish leaves it to the last will too.
  if (client_ && client_->connected()) (void)client_->Publish(topics_.availability, "offline", true);
}

Result<std::unique_ptr<HomeLink>> HomeLink::Create(const AgentConfig& config, LogFn log) {
  const HomeConfig& h = config.home;
  if (h.mqtt.url.empty() && h.readings.empty() && h.exec_command.empty()) return std::unique_ptr<HomeLink>();
  std::unique_ptr<HomeLink> link(new HomeLink(config, std::move(log)));
  if (!h.mqtt.url.empty()) {
    auto password = ReadPassword(h.mqtt.password_file);
    if (!password.ok()) return password.status();
    mqtt::ClientOptions o;
    o.broker = *mqtt::ParseBrokerUrl(h.mqtt.url);
    o.client_id = h.mqtt.client_id.empty() ? "plugtherm-" + config.zone_id : h.mqtt.client_id;
    o.username = h.mqtt.username;
    o.password = *password;
    o.tls = {h.mqtt.ca_file, h.mqtt.cert_file, h.mqtt.key_file};
    o.will_topic = link->topics_.availability;
    o.will_payload = "offline";
    auto client = mqtt::Client::Start(o);
    if (!client.ok()) return client.status();
    link->client_ = std::move(client).value();
    // The client remembers every topic and subscribes again on each connect, so a failed
    // subscribe now is retried there rather than failing the agent.
    for (const std::string& t : link->readings_.Topics()) (void)link->client_->Subscribe(t);
    if (!h.zone_state_topic.empty()) (void)link->client_->Subscribe(h.zone_state_topic);
    if (!h.device.running_topic.empty()) (void)link->client_->Subscribe(h.device.running_topic);
    if (!h.presence.topic.empty()) (void)link->client_->Subscribe(h.presence.topic);
    if (!h.price.topic.empty()) (void)link->client_->Subscribe(h.price.topic);
    if (h.home_assistant)
      for (const std::string* t : {&link->topics_.mode_set, &link->topics_.target_set, &link->topics_.preset_set})
        (void)link->client_->Subscribe(*t);
    if (!h.setpoint_topic.empty()) link->sinks_.push_back(MakeMqttSink(link->client_.get(), h.setpoint_topic, h.setpoint_payload, h.setpoint_retain));
  }
  if (!h.exec_command.empty()) link->sinks_.push_back(MakeExecSink(h.exec_command, h.exec_timeout_s));
  if (h.home_assistant) link->RestoreSettings();
  return link;
}

namespace {
std::string SettingsPath(const AgentConfig& c) { return c.state_dir + "/home_settings.json"; }
}  // namespace

void HomeLink::RestoreSettings() {
  auto u = LoadUserSettings(SettingsPath(config_), config_.controller.bounds);
  if (!u.ok()) {
    log_("home settings not restored (defaults instead): " + u.status().message());
    return;
  }
  mode_ = u->mode;
  manual_c_ = u->manual_c;
  manual_until_ = u->manual_until;
  if (u->tradeoff && *u->tradeoff != tradeoff_) {
    tradeoff_ = *u->tradeoff;
    tradeoff_applied_ = false;
  }
  if (mode_ != HvacMode::kAuto || manual_c_ || !tradeoff_applied_)
    log_(fmt::format("home settings restored: mode {}, preset {}{}", ToString(mode_), PresetName(tradeoff_),
                     manual_c_ ? fmt::format(", manual target {:.1f} C", *manual_c_) : ""));
}

void HomeLink::SaveSettings() {
  UserSettings u{mode_, tradeoff_ != config_.controller.tradeoff ? std::optional<double>(tradeoff_) : std::nullopt, manual_c_,
                 manual_until_};
  if (Status s = SaveUserSettings(SettingsPath(config_), u); !s.ok()) log_("home settings not saved: " + s.message());
}

void HomeLink::Poll(int64_t wall_s, LocalSeconds local_now, control::DecisionCycle& cycle) {
  if (!tradeoff_applied_) tradeoff_applied_ = cycle.SetTradeoff(tradeoff_).ok();
  for (auto& sink : sinks_) sink->Poll();
  if (!client_) return;
  mqtt::Event e;
  while (client_->Take(e)) {
    switch (e.kind) {
      case mqtt::Event::Kind::kConnected:
        if (e.code != 0) {
          log_(fmt::format("mqtt: the broker refused the connection (CONNACK {})", e.code));
          break;
        }
        OnConnected();
        break;
      case mqtt::Event::Kind::kDisconnected:
        log_(fmt::format("mqtt: disconnected (reason {}); reconnecting, readings from MQTT will go stale", e.code));
        break;
      case mqtt::Event::Kind::kMessage: OnMessage(e, wall_s, local_now, cycle); break;
      case mqtt::Event::Kind::kError:
        // The network thread retries every few seconds: each different reason once.
        if (e.payload != last_mqtt_error_) log_("mqtt: " + e.payload);
        last_mqtt_error_ = e.payload;
        break;
    }
  }
}

void HomeLink::OnConnected() {
  log_(fmt::format("mqtt: connected to {}", config_.home.mqtt.url));
  last_mqtt_error_.clear();
  publish_failed_ = false;
  PublishRetained(topics_.availability, "online");
  if (!config_.home.home_assistant) return;
  PublishRetained(topics_.mode, ToString(mode_));
  PublishRetained(topics_.preset, PresetName(tradeoff_));
  if (!config_.home.ha.discovery) return;
  for (const MqttMessage& m : DiscoveryMessages(config_.zone_id, topics_, config_.home.ha, config_.controller.bounds, PLUGTHERM_VERSION))
    PublishRetained(m.topic, m.payload);
}

void HomeLink::Refuse(const std::string& topic, const Status& why) {
  log_(fmt::format("mqtt: refused a message on {}: {}", topic, why.message()));
}

void HomeLink::OnMessage(const mqtt::Event& e, int64_t wall_s, LocalSeconds local_now, control::DecisionCycle& cycle) {
  if (e.topic == config_.home.zone_state_topic) {
    auto state = dds::ZoneStateFromJson(e.payload, config_.zone_id);
    if (state.ok()) {
      zone_states_.push_back(*state);
    } else {
      ++rejected_payloads_;
      Refuse(e.topic, state.status());
    }
    return;
  }
  if (e.topic == config_.home.device.running_topic) {
    if (Status s = OfferDeviceReport(e.payload, wall_s); !s.ok()) {
      ++rejected_payloads_;
      Refuse(e.topic, s);
    }
  }
  if (e.topic == config_.home.presence.topic) {
    if (Status s = presence_.Offer(e.payload, config_.home.presence.field, ReportClockS(wall_s)); !s.ok()) {
      ++rejected_payloads_;
      Refuse(e.topic, s);
    }
  }
  if (e.topic == config_.home.price.topic) {
    if (Status s = price_.Offer(e.payload, config_.home.price, local_now); !s.ok()) {
      ++rejected_payloads_;
      Refuse(e.topic, s);
    }
  }
  if (Status s = readings_.Offer(e.topic, e.payload, wall_s); !s.ok()) {
    ++rejected_payloads_;
    Refuse(e.topic, s);
  }
  if (!config_.home.home_assistant) return;
  const control::SetpointBounds& bounds = config_.controller.bounds;
  Status refused;
  if (e.topic == topics_.mode_set) {
    auto mode = ParseMode(e.payload);
    if (mode.ok() && *mode != mode_) SetMode(*mode, local_now, cycle.setpoint_c());
    // The same mode again (Home Assistant's turn-on resends "auto") changes nothing: a manual
    // target set a minute before stays.
    refused = mode.status();
  } else if (e.topic == topics_.target_set) {
    auto target = ParseTargetTemperature(e.payload, bounds);
    if (target.ok()) {
      manual_c_ = *target;
      manual_until_ = ManualTargetEnd(local_now, config_.home.ha.manual_hold_hours, config_.controller);
      log_(fmt::format("home assistant: manual target {:.1f} C for {} s", *target, manual_until_ - local_now));
      PublishRetained(topics_.target, fmt::format("{:.1f}", *target));
      if (mode_ == HvacMode::kAuto) SendSetpoint(Command(*target, true, last_step_, control::SetpointSource::kManual, local_now));  // a person expects it now, not next period
    }
    refused = target.status();
  } else if (e.topic == topics_.preset_set) {
    auto preset = ParsePreset(e.payload, config_.home.ha.presets, config_.controller.tradeoff);
    if (preset.ok()) {
      if (Status s = cycle.SetTradeoff(preset->tradeoff); s.ok()) {
        tradeoff_ = preset->tradeoff;
        log_(fmt::format("home assistant: preset {} (trade-off {})", preset->name, preset->tradeoff));
        PublishRetained(topics_.preset, PresetName(tradeoff_));
      }
    }
    refused = preset.status();
  }
  if (!refused.ok()) {
    ++rejected_commands_;
    Refuse(e.topic, refused);
  } else if (e.topic == topics_.mode_set || e.topic == topics_.target_set || e.topic == topics_.preset_set) {
    SaveSettings();
  }
}

Status HomeLink::OfferDeviceReport(const std::string& payload, int64_t wall_s) {
  const DeviceConfig& d = config_.home.device;
  // Unstamped, a report is as old as its arrival.
  double at_s = ReportClockS(wall_s);
  if (!d.time_field.empty()) {
    auto stamped = ReportTimeSeconds(payload, d.time_field);
    if (!stamped.ok()) return stamped.status();
    at_s = *stamped;
  }
  return device_.Offer(payload, d.running_field, at_s);
}

bool HomeLink::TakeZoneState(msg::ZoneState& state) {
  if (zone_states_.empty()) return false;
  state = zone_states_.front();
  zone_states_.pop_front();
  return true;
}

bool HomeLink::StepDue(int64_t wall_s) {
  if (wall_s < next_step_wall_s_) return false;
  next_step_wall_s_ = wall_s + static_cast<int64_t>(TimerStepSeconds(config_));
  return true;
}

void HomeLink::SetMode(HvacMode mode, LocalSeconds local_now, double setpoint_c) {
  mode_ = mode;
  // Off hands the zone to the person: a target set before it is dropped; one set while off
  // is kept for when it is turned on.
  if (mode_ == HvacMode::kOff) manual_c_.reset();
  log_(fmt::format("home assistant: mode {}", ToString(mode_)));
  PublishRetained(topics_.mode, ToString(mode_));
  if (mode_ != HvacMode::kOff) return;
  // Home Assistant's Off means the device is off, now: not at the next decision.
  const SetpointCommand off = Command(setpoint_c, false, last_step_, control::SetpointSource::kManual, local_now);
  SendSetpoint(off);
  PublishAction(off, last_indoor_c_);
}

namespace {
std::string ChangeoverPath(const AgentConfig& c) { return c.state_dir + "/" + kChangeoverFile; }
// Saved evidence older than this many of the changeover's memory time constants is not resumed.
constexpr double kStaleChangeoverMemories = 4;
}  // namespace

void HomeLink::StartChangeover(const control::Observation& measured, LocalSeconds local_now) {
  const control::ChangeoverOptions& options = config_.home.device.changeover_options;
  auto saved = LoadChangeoverEvidence(ChangeoverPath(config_));
  if (!saved.ok()) log_("changeover: evidence not restored (starting afresh): " + saved.status().message());
  std::optional<control::ChangeoverEvidence> evidence = saved.ok() ? *saved : std::nullopt;
  // Evidence from before a long stop (the changeover was off, the agent away for days) has decayed
  // to nothing, and its side says nothing of today's weather.
  if (evidence && evidence->last_time && static_cast<double>(local_now - *evidence->last_time) > kStaleChangeoverMemories * options.memory_s) {
    log_("changeover: saved evidence too old to resume; starting afresh");
    evidence.reset();
  }
  // The device's own mode wins over the file: a person may have switched it while the agent was down.
  if (evidence && measured.cooling && *measured.cooling != evidence->cooling) {
    log_(fmt::format("changeover: the device runs {}, not the saved side; starting afresh on it", *measured.cooling ? "cooling" : "heating"));
    evidence.reset();
  }
  if (evidence) {
    changeover_.emplace(options, *evidence);
    log_(fmt::format("changeover: resumed on the {} side ({} changes so far)", changeover_->cooling() ? "cooling" : "heating",
                     changeover_->changes()));
  } else if (measured.cooling) {
    changeover_.emplace(options, *measured.cooling);
  } else {
    changeover_.emplace(options, measured.indoor_c, measured.outdoor_c);
  }
}

void HomeLink::SaveChangeover() {
  const Status s = SaveChangeoverEvidence(ChangeoverPath(config_), changeover_->evidence());
  // Each different failure once: a full disk must not fill the log every ten minutes.
  if (!s.ok() && s.message() != last_changeover_save_error_) log_("changeover: evidence not saved: " + s.message());
  last_changeover_save_error_ = s.ok() ? "" : s.message();
}

bool HomeLink::Cooling(LocalSeconds local_now) const {
  return changeover_ ? changeover_->cooling() : config_.controller.comfort.IsSummer(ToCivil(local_now).month);
}

void HomeLink::ObserveForChangeover(const control::Observation& measured, const control::Decision& d, LocalSeconds local_now,
                                    bool occupied) {
  const bool was_cooling = changeover_->cooling();
  control::ChangeoverReading r;
  r.time = local_now;
  r.indoor_c = measured.indoor_c;
  r.occupied = occupied;
  if (std::isfinite(d.pmv)) r.pmv = d.pmv;
  // A device that says only "on" ran its current side.
  r.ran_cooling = measured.cooling ? measured.cooling : last_running_s_ > 0 ? std::optional<bool>(was_cooling) : std::nullopt;
  r.running_s = last_running_s_;
  r.setpoint_c = d.setpoint_c;
  changeover_->Observe(r);
  SaveChangeover();
  if (changeover_->cooling() != was_cooling)
    log_(fmt::format("changeover: {} from now on (indoor {:.1f} C, PMV {:.2f})", changeover_->cooling() ? "cooling" : "heating",
                     measured.indoor_c, d.pmv));
}

SetpointCommand HomeLink::Command(double setpoint_c, bool hvac_on, int64_t step, control::SetpointSource source,
                                  LocalSeconds local_now) const {
  return {setpoint_c, hvac_on, step, static_cast<uint8_t>(source), Cooling(local_now)};
}

void HomeLink::PublishAction(const SetpointCommand& command, double indoor_c) {
  PublishRetained(topics_.action,
                  HvacAction(command, indoor_c, device_.known() ? std::optional<bool>(device_.running()) : std::nullopt));
}

control::Decision HomeLink::Decide(control::DecisionCycle& cycle, const control::Observation& measured, LocalSeconds local_now) {
  last_local_ = local_now;
  // Presence is the home's, not the zone's readings (it does not travel in ZoneState): it joins
  // here, timed by the clock FillReadings used for this step.
  control::Observation obs = measured;
  if (!config_.home.presence.topic.empty()) obs.present = presence_.At(device_now_s_, config_.home.presence.max_age_s);
  // The step just ended is billed at the price now (a price changes on the hour, a step is 10 min).
  const std::optional<double> price = price_.Now(local_now, config_.home.price.max_age_s);
  if (price && std::isfinite(obs.energy_kwh)) cost_eur_ += obs.energy_kwh * *price;
  if (manual_c_ && local_now >= manual_until_) {
    log_(fmt::format("manual target {:.1f} C ended; learning resumes", *manual_c_));
    manual_c_.reset();
    SaveSettings();
  }
  if (config_.home.device.AutoChangeover() && !changeover_) StartChangeover(measured, local_now);
  // A device switched between heating and cooling says which way it works while idle too, so the
  // rule's side follows the changeover.
  if (changeover_ && !obs.cooling) obs.cooling = changeover_->cooling();
  control::Decision d;
  if (mode_ == HvacMode::kOff) {
    d = cycle.StepManual(obs, cycle.setpoint_c());
    d.hvac_on = false;
  } else {
    d = manual_c_ ? cycle.StepManual(obs, *manual_c_) : cycle.Step(obs);
  }
  learnt_preference_ = cycle.preference();  // a manual change just closed may have moved it
  if (changeover_) ObserveForChangeover(measured, d, local_now, obs.present.value_or(cycle.config().IsOccupied(local_now)));
  d = safety_.Apply(d, obs, local_now, Cooling(local_now), mode_ == HvacMode::kOff);
  if (!safety_.reason().empty() && safety_.reason() != last_safety_log_) log_(safety_.reason());
  last_safety_log_ = safety_.reason();
  return d;
}

void HomeLink::SendSetpoint(const SetpointCommand& c) {
  for (auto& sink : sinks_) {
    Status s = sink->Send(c);
    if (!s.ok() && !send_failed_) log_("set-point not sent: " + s.message() + " (further failures not logged until one succeeds)");
    send_failed_ = !s.ok();
  }
}

void HomeLink::PublishRetained(const std::string& topic, const std::string& payload) {
  if (!client_) return;
  Status s = client_->Publish(topic, payload, true);
  if (!s.ok() && !publish_failed_) log_(s.message() + " (further failures not logged until reconnected)");
  publish_failed_ = !s.ok();
}

std::string HomeLink::PresetName(double tradeoff) const {
  for (const Preset& p : config_.home.ha.presets)
    if (p.tradeoff == tradeoff) return p.name;
  return kNoPreset;
}

void HomeLink::Publish(const control::Decision& d, const msg::AgentStatus& s) {
  // Every step, a hold too (the set-point kept): a house in lockstep waits for each answer.
  last_step_ = s.step();
  last_indoor_c_ = s.indoor_c();
  // Off is sent every step too (d.hvac_on is false then): a device that missed it, or a hook
  // restarted with the agent, is switched off all the same.
  const SetpointCommand command = Command(d.setpoint_c, d.hvac_on, s.step(), d.source, last_local_);
  SendSetpoint(command);
  if (!client_) return;
  nlohmann::json j = {{"indoor_c", Num(s.indoor_c())},
                      {"indoor_rh_pct", Num(s.indoor_rh_pct())},
                      {"pmv", Num(s.pmv())},
                      {"setpoint_c", Num(s.setpoint_c())},
                      {"hvac_on", d.hvac_on},
                      {"price_eur_kwh", Num(price_.Now(last_local_, config_.home.price.max_age_s).value_or(NAN))},
                      {"prices_ahead_eur_kwh", price_.Ahead(last_local_)},
                      {"cost_eur", cost_eur_},
                      {"source", control::ToString(d.source)},
                      {"mode", ToString(mode_)},
                      {"preset", PresetName(tradeoff_)},
                      {"tradeoff", tradeoff_},
                      {"learnt_preference", learnt_preference_},
                      {"safe_state", safety_.reason().empty() ? nlohmann::json(nullptr) : nlohmann::json(safety_.reason())},
                      {"epsilon", Num(s.epsilon())},
                      {"model_version", s.model_version()},
                      {"last_retrain_time_s", s.last_retrain_time_s()},
                      {"trainer_reachable", s.trainer_reachable()},
                      {"holding", s.holding()},
                      {"hold_reason", s.hold_reason()},
                      {"rejected_readings", s.rejected_readings()},
                      {"rejected_payloads", rejected_payloads_},
                      {"rejected_commands", rejected_commands_},
                      {"manual_until_s", manual_c_ ? nlohmann::json(manual_until_) : nlohmann::json(nullptr)},
                      {"book_seq", s.book_seq()}};
  // replace: a reason may quote a sensor file's bytes, which need not be UTF-8.
  PublishRetained(topics_.state, j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  if (!config_.home.home_assistant) return;
  PublishRetained(topics_.target, fmt::format("{:.1f}", d.setpoint_c));
  PublishAction(command, s.indoor_c());
  if (std::isfinite(s.indoor_c())) PublishRetained(topics_.current_c, fmt::format("{:.2f}", s.indoor_c()));
  if (std::isfinite(s.indoor_rh_pct())) PublishRetained(topics_.current_rh, fmt::format("{:.1f}", s.indoor_rh_pct()));
}

}  // namespace plugtherm::edge
