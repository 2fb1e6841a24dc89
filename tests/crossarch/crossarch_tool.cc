// plugtherm-crossarch: the halves of the cross-architecture checks (tests/crossarch/crossarch.sh),
// built natively and for armel, each half run on one architecture and its output read on the
// other.
//   train MODEL_FILE    retrains the nfq controller's network on a seeded synthetic book and
//                       writes EncodeQModel's bytes
//   decide MODEL_FILE   decodes the model and prints the decision cycle's decisions and Q values
//                       on a fixed sequence of observations (one line per step)
//   write-book BOOK     writes a seeded set of transitions of two zones to a Transitions Book
//   read-book BOOK      prints every field of every transition in the book (floats in hex)
//   expect-book         prints what read-book must print for write-book's transitions
// Everything is seeded and uses plugtherm::Random, whose sequence is the same on every platform.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/control/decision_cycle.h"
#include "core/learning/q_model_codec.h"
#include "core/storage/transitions_book.h"

namespace plugtherm {
namespace {

constexpr uint64_t kSeed = 20240607;
const LocalSeconds kStart = FromCivil(2021, 1, 4, 6, 0);

control::ControllerConfig Config() { return control::PresetConfig(control::ControllerVariant::kNfq); }

// Transitions of one zone, 10 minutes apart through the occupied hours: a zone whose indoor
// temperature follows the set-point, whose energy grows with the set-point and falls with the
// outdoor temperature, and whose PMV follows the indoor temperature, so that a network trained on
// it tells states and actions apart. Values cover each column's range (negative outdoor
// temperatures, terminals, every action).
std::vector<control::Transition> SyntheticTransitions(const std::string& zone, int n, uint64_t seed) {
  Random rng(seed);
  std::vector<control::Transition> out;
  for (int i = 0; i < n; ++i) {
    control::Transition t;
    t.zone_id = zone;
    t.seq = i + 1;
    t.step_time = kStart + static_cast<LocalSeconds>(i / 90) * 86400 + (i % 90) * 600;
    t.state = {static_cast<float>(rng.Uniform(-10, 15)), static_cast<float>(rng.Uniform(0, 800)),
               static_cast<float>(rng.Uniform(25, 65)), static_cast<float>(rng.Uniform(17, 28))};
    t.action = static_cast<control::Action>(rng.Below(3));
    t.setpoint_c = 20 + rng.Below(8);
    const double move = t.action == control::Action::kIncrease ? 1 : t.action == control::Action::kDecrease ? -1 : 0;
    t.next_state = t.state;
    t.next_state[3] = static_cast<float>(t.state[3] + 0.4 * (t.setpoint_c + move - t.state[3]) + rng.Uniform(-0.2, 0.2));
    t.energy_kwh = std::max(0.0, 0.02 * (t.setpoint_c + move - t.state[0]) + rng.Uniform(0, 0.02));
    t.pmv = (t.state[3] - 23.5) / 2.5;
    t.next_pmv = (t.next_state[3] - 23.5) / 2.5;
    t.terminal = std::abs(t.next_pmv) > 1.5;
    out.push_back(t);
  }
  return out;
}

int Fail(const Status& s) {
  std::fprintf(stderr, "plugtherm-crossarch: %s\n", s.ToString().c_str());
  return 1;
}

int Train(const std::string& path) {
  const control::ControllerConfig config = Config();
  const auto book = SyntheticTransitions("crossarch", 400, kSeed);
  control::RetrainRequest request;
  request.zone_id = "crossarch";
  request.up_to_seq = static_cast<int64_t>(book.size());
  request.init_seed = kSeed;
  request.base_model = learning::QModel(config.network);
  Random init(kSeed);
  request.base_model.mlp().InitializeRandom(init);  // as a new decision cycle does
  auto model = control::RetrainNfq(config, request, book);
  if (!model.ok()) return Fail(model.status());
  const std::vector<uint8_t> bytes = learning::EncodeQModel(*model);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return out.good() ? 0 : Fail(Status::IoError("cannot write " + path));
}

int Decide(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  control::ControllerConfig config = Config();
  // Decisions of the decoded model alone: no retrain, no first-week prior, no exploration.
  config.min_transitions_to_train = 100000;
  config.prior_days = 0;
  config.exploration.initial_epsilon = 0;
  config.exploration.floor = 0;
  auto model = learning::DecodeQModel(bytes, config.network);
  if (!model.ok()) return Fail(model.status());
  ManualClock clock(kStart);
  auto cycle = control::DecisionCycle::Create(config, "crossarch", nullptr, &clock);
  if (!cycle.ok()) return Fail(cycle.status());
  (*cycle)->SetModel(*model, 1, 0);  // no book: nothing to centre TD errors by
  Random rng(kSeed + 1);
  for (int step = 0; step < 120; ++step) {
    control::Observation o;
    o.outdoor_c = rng.Uniform(-10, 15);
    o.solar_w_m2 = rng.Uniform(0, 800);
    o.indoor_rh_pct = rng.Uniform(25, 65);
    o.indoor_c = rng.Uniform(17, 28);
    o.energy_kwh = rng.Uniform(0, 0.3);
    const learning::StateVector sensors{static_cast<float>(o.outdoor_c), static_cast<float>(o.solar_w_m2),
                                        static_cast<float>(o.indoor_rh_pct), static_cast<float>(o.indoor_c)};
    const learning::QValues q = (*cycle)->model().Evaluate(
        control::MakeFeatures(config.features, sensors, (*cycle)->setpoint_c(), clock.Now()));
    const control::Decision d = (*cycle)->Step(o);
    std::printf("%d setpoint %.1f action %d source %s q %.9g %.9g %.9g\n", step, d.setpoint_c,
                static_cast<int>(d.action), control::ToString(d.source), q[0], q[1], q[2]);
    clock.Advance(config.period_s);
  }
  return 0;
}

std::vector<control::Transition> BookTransitions() {
  auto a = SyntheticTransitions("zone-a", 250, kSeed + 2);
  const auto b = SyntheticTransitions("zone-b", 40, kSeed + 3);
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void Print(const control::Transition& t) {
  std::printf("%s %lld %lld s %a %a %a %a a %d n %a %a %a %a e %a pmv %a %a term %d sp %a\n", t.zone_id.c_str(),
              static_cast<long long>(t.seq), static_cast<long long>(t.step_time), t.state[0], t.state[1], t.state[2],
              t.state[3], static_cast<int>(t.action), t.next_state[0], t.next_state[1], t.next_state[2],
              t.next_state[3], t.energy_kwh, t.pmv, t.next_pmv, t.terminal ? 1 : 0, t.setpoint_c);
}

int WriteBook(const std::string& path) {
  auto book = storage::TransitionsBook::Open(path);
  if (!book.ok()) return Fail(book.status());
  const Status s = (*book)->AppendAll(BookTransitions());
  return s.ok() ? 0 : Fail(s);
}

int ReadBook(const std::string& path) {
  auto book = storage::TransitionsBook::Open(path);
  if (!book.ok()) return Fail(book.status());
  auto zones = (*book)->Zones();
  if (!zones.ok()) return Fail(zones.status());
  for (const std::string& zone : *zones) {
    auto ts = (*book)->Load(zone);
    if (!ts.ok()) return Fail(ts.status());
    for (const auto& t : *ts) Print(t);
  }
  return 0;
}

int ExpectBook() {
  for (const auto& t : BookTransitions()) Print(t);
  return 0;
}

}  // namespace
}  // namespace plugtherm

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  const std::string arg = argc > 2 ? argv[2] : "";
  if (cmd == "train" && !arg.empty()) return plugtherm::Train(arg);
  if (cmd == "decide" && !arg.empty()) return plugtherm::Decide(arg);
  if (cmd == "write-book" && !arg.empty()) return plugtherm::WriteBook(arg);
  if (cmd == "read-book" && !arg.empty()) return plugtherm::ReadBook(arg);
  if (cmd == "expect-book") return plugtherm::ExpectBook();
  std::fprintf(stderr, "usage: plugtherm-crossarch train|decide|write-book|read-book FILE, or expect-book\n");
  return 2;
}
