// Each DDS message as its receiver gets it: either CDR bytes (what arrives on the wire) or
// fields drawn from the input (NaN, infinities, huge and negative numbers, any string). The
// receiver's rule (dds::CheckReceived, dds::FromMessage, then what the receiver does with an
// accepted sample) must refuse or handle every one without crashing. One target per message,
// chosen by PLUGTHERM_FUZZ_MESSAGE (the message's type name).
#include <fuzzer/FuzzedDataProvider.h>

#include "core/control/decision_cycle.h"
#include "core/dds/cdr.h"
#include "core/dds/conversions.h"
#include "core/learning/q_model_codec.h"
#include "core/util/clock.h"
#include "edge_agent/model_acceptance.h"
#include "tests/fuzz/fuzz_util.h"

namespace plugtherm::fuzz {
namespace {

double Number(FuzzedDataProvider& p) {
  switch (p.ConsumeIntegralInRange<int>(0, 5)) {
    case 0: return std::nan("");
    case 1: return p.ConsumeBool() ? INFINITY : -INFINITY;
    case 2: return p.ConsumeFloatingPoint<double>();
    default: return p.ConsumeFloatingPointInRange<double>(-100, 2000);
  }
}
int64_t Int(FuzzedDataProvider& p) { return p.ConsumeBool() ? p.ConsumeIntegral<int64_t>() : p.ConsumeIntegralInRange<int64_t>(-2, 100000); }
std::string Zone(FuzzedDataProvider& p) { return p.ConsumeBool() ? "zone0" : p.ConsumeRandomLengthString(300); }
std::vector<uint8_t> Bytes(FuzzedDataProvider& p) { return p.ConsumeBytes<uint8_t>(p.ConsumeIntegralInRange<size_t>(0, 4096)); }

void Fill(FuzzedDataProvider& p, msg::ZoneState& m) {
  m.zone_id(Zone(p)); m.step(Int(p)); m.time_s(Int(p)); m.outdoor_c(Number(p)); m.solar_w_m2(Number(p));
  m.indoor_rh_pct(Number(p)); m.indoor_c(Number(p)); m.mean_radiant_c(Number(p)); m.energy_kwh(Number(p));
}
void Fill(FuzzedDataProvider& p, msg::Setpoint& m) {
  m.zone_id(Zone(p)); m.step(Int(p)); m.setpoint_c(Number(p)); m.hvac_on(p.ConsumeBool()); m.source(p.ConsumeIntegral<uint8_t>());
}
void Fill(FuzzedDataProvider& p, msg::Transition& m) {
  m.zone_id(Zone(p)); m.seq(Int(p)); m.step_time_s(Int(p));
  for (size_t i = 0; i < 4; ++i) { m.state()[i] = Number(p); m.next_state()[i] = Number(p); }
  m.action(p.ConsumeIntegral<uint8_t>()); m.energy_kwh(Number(p)); m.pmv(Number(p)); m.next_pmv(Number(p));
  m.terminal(p.ConsumeBool()); m.setpoint_c(Number(p));
}
void Fill(FuzzedDataProvider& p, msg::TrainRequest& m) {
  m.zone_id(Zone(p)); m.request_id(p.ConsumeIntegral<uint64_t>()); m.up_to_seq(Int(p)); m.tradeoff(Number(p));
  m.init_seed(p.ConsumeIntegral<uint64_t>()); m.base_version(p.ConsumeIntegral<uint64_t>()); m.config_digest(p.ConsumeIntegral<uint64_t>());
  m.base_model(Bytes(p));
}
void Fill(FuzzedDataProvider& p, msg::TrainRefusal& m) {
  m.zone_id(Zone(p)); m.request_id(p.ConsumeIntegral<uint64_t>()); m.agent_digest(p.ConsumeIntegral<uint64_t>());
  m.trainer_digest(p.ConsumeIntegral<uint64_t>());
}
void Fill(FuzzedDataProvider& p, msg::ModelUpdate& m) {
  m.zone_id(Zone(p)); m.version(p.ConsumeIntegral<uint64_t>()); m.request_id(p.ConsumeIntegral<uint64_t>());
  m.trained_up_to_seq(Int(p)); m.model(Bytes(p));
}
void Fill(FuzzedDataProvider& p, msg::AgentStatus& m) {
  m.zone_id(Zone(p)); m.time_s(Int(p)); m.step(Int(p)); m.indoor_c(Number(p)); m.pmv(Number(p)); m.setpoint_c(Number(p));
  m.book_seq(Int(p)); m.retrains(Int(p)); m.td_squared_sum(Number(p)); m.td_count(Int(p));
}
void Fill(FuzzedDataProvider& p, msg::BookWatermark& m) { m.zone_id(Zone(p)); m.contiguous_seq(Int(p)); }

// What each receiver does with a sample its rule accepted.
void Use(const msg::ZoneState& m) {
  if (!dds::CheckReceived(m).ok()) return;
  const control::ControllerConfig config = control::PresetConfig(control::ControllerVariant::kNfq);
  ManualClock clock(m.time_s());
  auto cycle = control::DecisionCycle::Create(config, m.zone_id(), nullptr, &clock);
  Require(cycle.ok(), "the product's controller starts");
  const control::Decision d = (*cycle)->Step(dds::ToObservation(m));  // bad readings: held and counted
  Require(d.setpoint_c >= config.bounds.min_c && d.setpoint_c <= config.bounds.max_c, "set-point within bounds");
}
void Use(const msg::Setpoint& m) {
  if (!dds::CheckReceived(m).ok()) return;
  Require(m.setpoint_c() >= control::kSetpointLowestC && m.setpoint_c() <= control::kSetpointHighestC, "set-point range");
}
void Use(const msg::Transition& m) {
  auto t = dds::FromMessage(m);
  if (!t.ok()) return;
  RequireFinite(t->energy_kwh + t->pmv + t->next_pmv + t->setpoint_c, "finite transition");
  for (size_t i = 0; i < 4; ++i) RequireFinite(t->state[i] + t->next_state[i], "finite state");
}
void Use(const msg::TrainRequest& m) {
  if (!dds::CheckReceived(m).ok()) return;
  Require(m.tradeoff() >= 0 && m.tradeoff() <= 1, "tradeoff range");
  (void)learning::DecodeQModel(m.base_model());  // the trainer's next step; refusal is fine
}
void Use(const msg::ModelUpdate& m) {
  const auto shape = control::PresetConfig(control::ControllerVariant::kNfq).network;
  control::RetrainRequest open;  // the open request a fuzzed answer must match
  open.zone_id = "zone0";
  open.request_id = m.request_id();
  open.base_version = m.version() - 1;
  open.up_to_seq = m.trained_up_to_seq();
  (void)edge::AcceptModelUpdate(m, open, shape);
}
void Use(const msg::TrainRefusal& m) { (void)dds::CheckReceived(m); }
void Use(const msg::AgentStatus& m) { (void)dds::CheckReceived(m); }
void Use(const msg::BookWatermark& m) {
  if (dds::CheckReceived(m).ok()) Require(m.contiguous_seq() >= 0, "watermark not negative");
}

template <typename M>
void Receive(const uint8_t* data, size_t size) {
  M m;
  if (size > 0 && (data[0] & 1)) {  // CDR bytes as they arrive
    if (!dds::FromCdr(data + 1, size - 1, m)) return;
  } else {
    FuzzedDataProvider p(data, size);
    Fill(p, m);
  }
  Use(m);
}

}  // namespace
}  // namespace plugtherm::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plugtherm;
  fuzz::Receive<msg::PLUGTHERM_FUZZ_MESSAGE>(data, size);
  return 0;
}
