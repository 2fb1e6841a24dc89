#include "edge_agent/agent_config.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <sys/stat.h>

#include "core/control/controller_config_keys.h"
#include "core/dds/dds_node.h"
#include "core/dds/domain.h"
#include "core/dds/qos_presets.h"
#include "core/dds/security.h"
#include "core/util/range_check.h"
#include "core/util/zone_id.h"
#include "edge_agent/mqtt/mqtt_client.h"
#include "edge_agent/outputs/setpoint_sink.h"

namespace plugtherm::edge {

Status LoadAgentConfig(const std::string& path, AgentConfig& c) {
  auto t = ParseTomlFile(path);
  if (!t.ok()) return t.status();
  TomlKeys k(*t, path);
  std::string trainer = c.trainer == TrainerMode::kRemote ? "remote" : "embedded";
  k.Get("zone_id", c.zone_id);
  k.Get("domain_id", c.domain_id);
  k.Get("profile_file", c.profile_file);
  k.Get("dds_link", c.dds_link);
  k.Get("security_dir", c.security_dir);
  k.Get("state_dir", c.state_dir);
  k.Get("trainer", trainer);
  k.Get("remote_timeout_s", c.remote_timeout_s);
  k.Get("lockstep", c.lockstep);
  k.Get("stale_periods", c.stale_periods);
  control::ReadControllerKeys(k, c.controller);
  if (Status s = ReadHomeKeys(*t, k, path, c.home); !s.ok()) return s;
  if (Status s = k.Finish(); !s.ok()) return s;
  if (trainer == "remote") c.trainer = TrainerMode::kRemote;
  else if (trainer == "embedded") c.trainer = TrainerMode::kEmbedded;
  else return Status::InvalidArgument(fmt::format("{}: key 'trainer' must be 'embedded' or 'remote', not '{}'", path, trainer));
  return Status::Ok();
}

double TimerStepSeconds(const AgentConfig& c) { return c.home.step_every_s > 0 ? c.home.step_every_s : c.controller.period_s; }

int64_t SetpointDeadlineMs(const AgentConfig& c) {
  if (c.lockstep) return 0;
  bool timer = false;  // as ReadingSet::DrivesSteps
  for (const ReadingSourceConfig& r : c.home.readings) timer = timer || r.reading == control::Reading::kIndoorC;
  const double step_s = timer ? TimerStepSeconds(c) : c.controller.period_s;
  const double retrain_s = (c.trainer == TrainerMode::kRemote ? c.remote_timeout_s : 0) + kRetrainAllowanceS;
  const double ms = std::ceil(((c.stale_periods + 1) * step_s + retrain_s) * 1000.0);
  // Only a day-long step timer with hundreds of stale steps goes past the cap: a promise that
  // long tells a device nothing.
  return static_cast<int64_t>(std::min(ms, static_cast<double>(dds::kMaxCommandDeadlineMs)));
}

Status ValidateAgentConfig(const AgentConfig& c) {
  if (Status s = ValidateZoneId(c.zone_id); !s.ok()) return Status::InvalidArgument("edge: " + s.message());
  if (Status s = CheckRanges({dds::DomainIdRange(c.domain_id),
                              {"remote_timeout_s", c.remote_timeout_s, 0.1, 3600},
                              {"stale_periods", static_cast<double>(c.stale_periods), 1, 1000}},
                             "edge");
      !s.ok())
    return s;
  if (!c.dds_link.empty())
    if (auto link = dds::LinkTimingNamed(c.dds_link, "edge: dds_link"); !link.ok()) return link.status();
  if (Status s = dds::CheckSecurityDir(c.security_dir, dds::EdgeIdentity(c.zone_id), "edge: security_dir"); !s.ok()) return s;
  if (Status s = control::ValidateControllerConfig(c.controller); !s.ok()) return Status::InvalidArgument("edge: " + s.message());
  if (Status s = ValidateHomeConfig(c.home); !s.ok()) return s;
  return Status::Ok();
}

// ---- Home tables ------------------------------------------------------------------------
namespace {

// A topic the agent subscribes or publishes to: one topic, not a filter.
bool IsPlainTopic(const std::string& topic) { return !topic.empty() && topic.find_first_of("#+") == std::string::npos; }

// A sub-table of `top`, or null when absent; a key of another type is refused.
const toml::table* SubTable(const toml::table& top, TomlKeys& k, const char* key) {
  k.Table(key);
  const toml::node* n = top.get(key);
  if (n == nullptr) return nullptr;
  if (n->as_table() == nullptr) k.Refuse(key, "a table");
  return n->as_table();
}

// String arrays are not among TomlKeys' readers: a command line is the one the edge needs.
Status ReadStrings(const toml::table& t, TomlKeys& k, const std::string& path, const char* where, const char* key,
                   std::vector<std::string>& out) {
  k.Table(key);
  const toml::node* n = t.get(key);
  if (n == nullptr) return Status::Ok();
  const toml::array* a = n->as_array();
  std::vector<std::string> values;
  if (a != nullptr)
    for (const toml::node& e : *a)
      if (auto v = e.value<std::string>()) values.push_back(*v);
  if (a == nullptr || values.empty() || values.size() != a->size())
    return Status::InvalidArgument(fmt::format("{}: key {}.{} must be a non-empty array of strings", path, where, key));
  out = std::move(values);
  return Status::Ok();
}

// A secret (the password, a private key) that anyone on the machine can read is no secret:
// refused, not silently used. A file not there yet (a config checked on another machine) is
// not an error here; opening it is, when the link starts.
Status CheckFileMode(const char* key, const std::string& file, bool secret) {
  struct stat st {};
  if (file.empty() || stat(file.c_str(), &st) != 0) return Status::Ok();
  if (!S_ISREG(st.st_mode)) return Status::InvalidArgument(fmt::format("key mqtt.{}: {} is not a file", key, file));
  if (secret && (st.st_mode & S_IRWXO))
    return Status::InvalidArgument(fmt::format("key mqtt.{}: {} has mode {:04o}, which lets others read it (chmod o-rwx)", key, file, st.st_mode & 07777));
  return Status::Ok();
}

Status CheckTlsFiles(const MqttConfig& m, bool tls) {
  if (!tls && !(m.ca_file.empty() && m.cert_file.empty() && m.key_file.empty()))
    return Status::InvalidArgument("keys mqtt.ca_file, cert_file and key_file need an mqtts:// url");
  if (m.cert_file.empty() != m.key_file.empty()) return Status::InvalidArgument("keys mqtt.cert_file and mqtt.key_file go together");
  if (Status s = CheckFileMode("ca_file", m.ca_file, false); !s.ok()) return s;
  if (Status s = CheckFileMode("cert_file", m.cert_file, false); !s.ok()) return s;
  return CheckFileMode("key_file", m.key_file, true);
}

Status ReadMqttKeys(const toml::table& t, const std::string& path, MqttConfig& m) {
  TomlKeys k(t, path, "mqtt");
  k.String("url", m.url, true);
  k.String("client_id", m.client_id);
  k.String("username", m.username);
  k.String("password_file", m.password_file);
  k.String("base_topic", m.base_topic);
  k.String("ca_file", m.ca_file);
  k.String("cert_file", m.cert_file);
  k.String("key_file", m.key_file);
  if (Status s = k.Finish(); !s.ok()) return s;
  auto a = mqtt::ParseBrokerUrl(m.url);
  if (!a.ok()) return Status::InvalidArgument(fmt::format("{}: key mqtt.url: {}", path, a.status().message()));
  if (Status s = CheckTlsFiles(m, a->tls); !s.ok()) return Status::InvalidArgument(fmt::format("{}: {}", path, s.message()));
  if (Status s = CheckFileMode("password_file", m.password_file, true); !s.ok())
    return Status::InvalidArgument(fmt::format("{}: {}", path, s.message()));
  if (m.base_topic.find_first_of("#+") != std::string::npos || (!m.base_topic.empty() && m.base_topic.back() == '/'))
    return Status::InvalidArgument(fmt::format("{}: key mqtt.base_topic must hold no wildcard and not end in /", path));
  return Status::Ok();
}

Status ReadOneReading(const toml::table& t, const std::string& path, const std::string& name, ReadingSourceConfig& r) {
  const std::string where = "readings." + name;
  auto reading = control::ParseReading(name);
  if (!reading) return Status::InvalidArgument(fmt::format("{}: unknown reading [{}] (outdoor_c, solar_w_m2, indoor_rh_pct, indoor_c, mean_radiant_c, energy_kwh)", path, where));
  r.reading = *reading;
  TomlKeys k(t, path, where);
  std::string source;
  k.String("source", source, true);
  k.String("device", r.device);
  k.String("topic", r.topic);
  k.String("field", r.field);
  k.Number("value", r.value);
  k.Number("max_age_s", r.max_age_s, 1, 7 * 86400.0);
  k.Bool("cumulative", r.cumulative);
  if (Status s = k.Finish(); !s.ok()) return s;
  auto fail = [&](const std::string& why) { return Status::InvalidArgument(fmt::format("{}: [{}] {}", path, where, why)); };
  const bool temp_or_rh = r.reading == control::Reading::kIndoorC || r.reading == control::Reading::kIndoorRhPct;
  if (source == "iio") {
    r.kind = SourceKind::kIio;
    if (!temp_or_rh) return fail("source 'iio' reads only indoor_c and indoor_rh_pct");
    if (r.device.empty()) return fail("source 'iio' needs device (/sys/bus/iio/devices/iio:deviceN)");
  } else if (source == "mqtt") {
    r.kind = SourceKind::kMqtt;
    if (!IsPlainTopic(r.topic)) return fail("source 'mqtt' needs a topic without wildcards");
  } else if (source == "constant") {
    r.kind = SourceKind::kConstant;
    if (Status s = control::CheckReading(r.reading, r.value); !s.ok()) return fail("value: " + s.message());
  } else {
    return fail(fmt::format("source must be 'iio', 'mqtt' or 'constant', not '{}'", source));
  }
  if (r.cumulative && (r.reading != control::Reading::kEnergyKwh || r.kind != SourceKind::kMqtt))
    return fail("cumulative applies to an energy_kwh meter read over mqtt");
  return Status::Ok();
}

Status ReadReadingsKeys(const toml::table& t, const std::string& path, HomeConfig& h) {
  TomlKeys k(t, path, "readings");
  k.Number("step_every_s", h.step_every_s, 1, 86400);
  k.String("zone_state_topic", h.zone_state_topic);
  for (const auto& [key, node] : t) {
    const std::string name(key.str());
    if (name == "step_every_s" || name == "zone_state_topic") continue;
    k.Table(name.c_str());
    const toml::table* sub = node.as_table();
    if (sub == nullptr) return Status::InvalidArgument(fmt::format("{}: readings.{} must be a table", path, name));
    ReadingSourceConfig r;
    if (Status s = ReadOneReading(*sub, path, name, r); !s.ok()) return s;
    h.readings.push_back(r);
  }
  return k.Finish();
}

Status ReadSetpointKeys(const toml::table& t, const std::string& path, HomeConfig& h) {
  TomlKeys k(t, path, "setpoint");
  if (const toml::table* m = SubTable(t, k, "mqtt")) {
    TomlKeys mk(*m, path, "setpoint.mqtt");
    mk.String("topic", h.setpoint_topic, true);
    mk.String("payload", h.setpoint_payload);
    mk.Bool("retain", h.setpoint_retain);
    if (Status s = mk.Finish(); !s.ok()) return s;
    if (Status s = CheckTemplate(h.setpoint_payload); !s.ok()) return Status::InvalidArgument(fmt::format("{}: key setpoint.mqtt.payload: {}", path, s.message()));
  }
  if (const toml::table* e = SubTable(t, k, "exec")) {
    TomlKeys ek(*e, path, "setpoint.exec");
    if (Status s = ReadStrings(*e, ek, path, "setpoint.exec", "command", h.exec_command); !s.ok()) return s;
    if (h.exec_command.empty()) return Status::InvalidArgument(fmt::format("{}: setpoint.exec.command is required", path));
    ek.Number("timeout_s", h.exec_timeout_s, 1, 3600);
    if (Status s = ek.Finish(); !s.ok()) return s;
    if (h.exec_command.front().empty() || h.exec_command.front()[0] != '/')
      return Status::InvalidArgument(fmt::format("{}: key setpoint.exec.command: the program must be an absolute path (it is run without a shell)", path));
    for (const std::string& a : h.exec_command)
      if (Status s = CheckTemplate(a); !s.ok()) return Status::InvalidArgument(fmt::format("{}: key setpoint.exec.command: {}", path, s.message()));
  }
  return k.Finish();
}

Status ReadHomeAssistantKeys(const toml::table& t, const std::string& path, HomeAssistantConfig& ha) {
  TomlKeys k(t, path, "home_assistant");
  k.Bool("discovery", ha.discovery);
  k.String("discovery_prefix", ha.discovery_prefix);
  k.String("name", ha.name);
  k.Number("manual_hold_hours", ha.manual_hold_hours, 0.0003, 168);  // about a second .. a week
  if (const toml::table* p = SubTable(t, k, "presets")) {
    ha.presets.clear();
    for (const auto& [key, node] : *p) {
      Preset preset{std::string(key.str()), 0};
      std::optional<double> v = node.value<double>();
      if (preset.name == "none" || preset.name.empty())
        return Status::InvalidArgument(fmt::format("{}: home_assistant.presets: 'none' is Home Assistant's own preset", path));
      if (!v || !(*v >= 0 && *v <= 1))
        return Status::InvalidArgument(fmt::format("{}: key home_assistant.presets.{} must be a trade-off 0..1", path, preset.name));
      preset.tradeoff = *v;
      ha.presets.push_back(preset);
    }
    if (ha.presets.empty()) return Status::InvalidArgument(fmt::format("{}: home_assistant.presets is empty", path));
  }
  if (Status s = k.Finish(); !s.ok()) return s;
  if (!IsPlainTopic(ha.discovery_prefix))
    return Status::InvalidArgument(fmt::format("{}: key home_assistant.discovery_prefix must be a topic without wildcards", path));
  return Status::Ok();
}

}  // namespace

Status ReadHomeKeys(const toml::table& top, TomlKeys& k, const std::string& path, HomeConfig& h) {
  if (const toml::table* t = SubTable(top, k, "mqtt"))
    if (Status s = ReadMqttKeys(*t, path, h.mqtt); !s.ok()) return s;
  if (const toml::table* t = SubTable(top, k, "readings"))
    if (Status s = ReadReadingsKeys(*t, path, h); !s.ok()) return s;
  if (const toml::table* t = SubTable(top, k, "setpoint"))
    if (Status s = ReadSetpointKeys(*t, path, h); !s.ok()) return s;
  if (const toml::table* t = SubTable(top, k, "home_assistant")) {
    h.home_assistant = true;
    if (Status s = ReadHomeAssistantKeys(*t, path, h.ha); !s.ok()) return s;
  }
  if (const toml::table* t = SubTable(top, k, "safety")) {
    TomlKeys sk(*t, path, "safety");
    sk.Number("stale_fallback_minutes", h.safety.stale_fallback_minutes, 0.01, 1440);
    sk.Number("frost_protection_c", h.safety.frost_protection_c, control::kSetpointLowestC, 15);
    if (Status s = sk.Finish(); !s.ok()) return s;
  }
  if (const toml::table* t = SubTable(top, k, "device")) {
    TomlKeys dk(*t, path, "device");
    dk.String("running_topic", h.device.running_topic, true);
    dk.String("running_field", h.device.running_field);
    dk.String("time_field", h.device.time_field);
    dk.Number("rated_power_w", h.device.rated_power_w, 0, kMaxRatedPowerW);
    dk.String("changeover", h.device.changeover);
    dk.Number("changeover_evidence_s", h.device.changeover_options.evidence_s);
    if (!h.device.running_topic.empty() && !IsPlainTopic(h.device.running_topic)) dk.Refuse("running_topic", "a topic without wildcards");
    if (h.device.changeover != "months" && !h.device.AutoChangeover()) dk.Refuse("changeover", "\"months\" or \"auto\"");
    if (Status s = dk.Finish(); !s.ok()) return s;
    if (Status s = control::ValidateChangeoverOptions(h.device.changeover_options); !s.ok())
      return Status::InvalidArgument(fmt::format("{}: [device] {}", path, s.message()));
  }
  if (const toml::table* t = SubTable(top, k, "presence")) {
    TomlKeys pk(*t, path, "presence");
    pk.String("topic", h.presence.topic, true);
    pk.String("field", h.presence.field);
    pk.Number("max_age_s", h.presence.max_age_s, 0, 30 * 86400.0);
    if (!IsPlainTopic(h.presence.topic)) pk.Refuse("topic", "a topic without wildcards");
    if (Status s = pk.Finish(); !s.ok()) return s;
  }
  if (const toml::table* t = SubTable(top, k, "price")) {
    TomlKeys pk(*t, path, "price");
    pk.String("topic", h.price.topic, true);
    pk.String("field", h.price.field);
    pk.String("today_field", h.price.today_field);
    pk.String("tomorrow_field", h.price.tomorrow_field);
    pk.Number("max_age_s", h.price.max_age_s, 0, 30 * 86400.0);
    if (!IsPlainTopic(h.price.topic)) pk.Refuse("topic", "a topic without wildcards");
    if (Status s = pk.Finish(); !s.ok()) return s;
  }
  return Status::Ok();
}

Status ValidateHomeConfig(const HomeConfig& h) {
  const bool mqtt = !h.mqtt.url.empty();
  for (const ReadingSourceConfig& r : h.readings)
    if (r.kind == SourceKind::kMqtt && !mqtt)
      return Status::InvalidArgument(fmt::format("edge: reading {} from mqtt needs [mqtt] url", control::RuleFor(r.reading).name));
  if (!h.zone_state_topic.empty() && !mqtt) return Status::InvalidArgument("edge: readings.zone_state_topic needs [mqtt] url");
  if (!h.setpoint_topic.empty() && !mqtt) return Status::InvalidArgument("edge: [setpoint.mqtt] needs [mqtt] url");
  if (h.home_assistant && !mqtt) return Status::InvalidArgument("edge: [home_assistant] needs [mqtt] url");
  if (!h.device.running_topic.empty() && !mqtt) return Status::InvalidArgument("edge: [device] running_topic needs [mqtt] url");
  if (!h.presence.topic.empty() && !mqtt) return Status::InvalidArgument("edge: [presence] topic needs [mqtt] url");
  if (!h.price.topic.empty() && !mqtt) return Status::InvalidArgument("edge: [price] topic needs [mqtt] url");
  return Status::Ok();
}

}  // namespace plugtherm::edge
