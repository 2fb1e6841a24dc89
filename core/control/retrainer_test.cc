#include "core/control/retrainer.h"

#include <gtest/gtest.h>

#include "core/util/random.h"
#include "core/control/training_set.h"

namespace plugtherm::control {
namespace {

// `days` of 10-minute transitions with random states, actions and costs.
std::vector<Transition> Book(int days, uint64_t seed) {
  Random rng(seed);
  std::vector<Transition> out;
  const LocalSeconds start = FromCivil(2024, 1, 1);
  for (int i = 0; i < days * 144; ++i) {
    Transition t;
    t.seq = i + 1;
    t.step_time = start + static_cast<LocalSeconds>(i) * 600;
    t.state = {static_cast<float>(rng.Uniform(0, 15)), static_cast<float>(rng.Uniform(0, 600)),
               static_cast<float>(rng.Uniform(30, 60)), static_cast<float>(rng.Uniform(19, 27))};
    t.action = static_cast<Action>(rng.Below(3));
    t.next_state = t.state;
    t.energy_kwh = rng.Uniform(0, 0.4);
    t.pmv = rng.Uniform(-1, 1);
    t.next_pmv = rng.Uniform(-1, 1);
    t.setpoint_c = 22;
    out.push_back(t);
  }
  return out;
}

learning::QModel Retrained(const ControllerConfig& config, const std::vector<Transition>& book) {
  RetrainRequest r;
  r.up_to_seq = static_cast<int64_t>(book.size());
  r.base_model = learning::QModel(config.network);
  Random rng(3);
  r.base_model.mlp().InitializeRandom(rng);
  auto model = RetrainNfq(config, r, book);
  EXPECT_TRUE(model.ok()) << model.status().ToString();
  return *model;
}

// Two books that differ only in the states of the days before the window: the window's
// retrains are the same, the whole book's are not; a change to the window's first day shows.
// (Energy and PMV are left alike, so the cost scaler, which replays the whole book, is too.
// Whole days are changed: Rprop follows gradient signs, which one sample rarely flips.)
TEST(RetrainNfq, FitsOnlyTheTrainingWindow) {
  ControllerConfig config = PresetConfig(ControllerVariant::kNfq);
  config.nfq.iterations = 2;
  config.nfq.epochs = 5;
  config.training_window_days = 3;
  const std::vector<Transition> a = Book(5, 1);
  auto shifted = [&a](size_t from, size_t to) {
    std::vector<Transition> b = a;
    for (size_t i = from; i < to; ++i) b[i].state[3] += 2.0f;
    return b;
  };
  const auto before_window = shifted(0, 2 * 144);
  const auto window_start = shifted(2 * 144, 3 * 144);
  EXPECT_EQ(Retrained(config, a).mlp().parameters(), Retrained(config, before_window).mlp().parameters());
  EXPECT_NE(Retrained(config, a).mlp().parameters(), Retrained(config, window_start).mlp().parameters());
  config.training_window_days = 0;
  EXPECT_NE(Retrained(config, a).mlp().parameters(), Retrained(config, before_window).mlp().parameters());
}

TEST(ControllerConfig, RefusesANegativeTrainingWindow) {
  ControllerConfig config = PresetConfig(ControllerVariant::kNfq);
  config.training_window_days = -1;
  const Status s = ValidateControllerConfig(config);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.ToString().find("training_window_days"), std::string::npos) << s.ToString();
}

}  // namespace
}  // namespace plugtherm::control
