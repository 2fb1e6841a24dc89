// plugtherm-bench: the learning core's costs.
//   BM_NfqRetrain/N  one full retrain as the controller does it (nfq-paper's network and epochs)
//   BM_NfqRetrainAgent/N  the same with nfq, plugtherm-edge's default controller
//   BM_GradientPass/kernel  one epoch's gradient over 4000 samples of nfq's network, on each
//                    kernel this machine has (0 portable, 1 AVX2 where it runs: the same bits)
//   BM_Decide        one decision of the cycle, retrain excluded (nfq-paper; BM_DecideAgent: nfq)
//   BM_Pmv           one ISO 7730 PMV evaluation
#include <benchmark/benchmark.h>

#include "core/comfort/pmv.h"
#include "core/control/decision_cycle.h"
#include "core/control/training_set.h"

namespace plugtherm {
namespace {

std::vector<control::Transition> SyntheticBook(int n) {
  Random rng(17);
  std::vector<control::Transition> out;
  for (int i = 0; i < n; ++i) {
    control::Transition t;
    t.seq = i + 1;
    t.state = {static_cast<float>(rng.Uniform(0, 15)), static_cast<float>(rng.Uniform(0, 600)),
               static_cast<float>(rng.Uniform(30, 60)), static_cast<float>(rng.Uniform(19, 27))};
    t.action = static_cast<control::Action>(rng.Below(3));
    t.next_state = t.state;
    t.next_state[3] += static_cast<float>(rng.Uniform(-1, 1));
    t.energy_kwh = rng.Uniform(0, 0.4);
    t.next_pmv = rng.Uniform(-1, 1);
    t.terminal = rng.Uniform() < 0.02;
    out.push_back(t);
  }
  return out;
}

// FLOPs of one retrain (multiply-adds counted as 2, tanh and Rprop left out): per sample and
// epoch a forward (every layer), the weight gradients (every layer) and the deltas (every layer
// but the first, which Mlp::Backward skips); per iteration a forward over the next states, once
// per action when the action is a network input.
double RetrainFlops(const control::ControllerConfig& cfg, int n) {
  const auto w = cfg.network.Widths();
  double macs = 0, delta_macs = 0;
  for (size_t i = 1; i < w.size(); ++i) {
    macs += static_cast<double>(w[i]) * w[i - 1];
    if (i > 1) delta_macs += static_cast<double>(w[i]) * w[i - 1];
  }
  const double per_epoch = n * 2 * (2 * macs + delta_macs);
  const int target_forwards =
      learning::ActionEncodingOf(cfg.network) == learning::ActionEncoding::kActionInput ? learning::kActionCount : 1;
  const double per_iteration_targets = n * 2 * macs * target_forwards;
  return cfg.nfq.iterations * (cfg.nfq.epochs * per_epoch + per_iteration_targets);
}

void RetrainBenchmark(benchmark::State& state, const control::ControllerConfig& cfg) {
  const int n = static_cast<int>(state.range(0));
  const auto book = SyntheticBook(n);
  const auto cost = control::ReplayCostModel(book, 0.5);
  const auto samples = control::BuildTrainingSet(book, cost, cfg);
  learning::NfqTrainer trainer(cfg.nfq);
  Random rng(1);
  for (auto _ : state) {
    learning::QModel model(cfg.network);
    benchmark::DoNotOptimize(trainer.Retrain(model, samples, rng, false));
  }
  state.counters["flop_per_retrain"] = RetrainFlops(cfg, n);
  state.counters["flops"] = benchmark::Counter(RetrainFlops(cfg, n), benchmark::Counter::kIsIterationInvariantRate);
}
void BM_NfqRetrain(benchmark::State& state) { RetrainBenchmark(state, control::ControllerConfig{}); }
BENCHMARK(BM_NfqRetrain)->Arg(4000)->Unit(benchmark::kMillisecond)->MinTime(3.0);
void BM_NfqRetrainAgent(benchmark::State& state) {
  RetrainBenchmark(state, control::PresetConfig(control::ControllerVariant::kNfq));
}
BENCHMARK(BM_NfqRetrainAgent)->Arg(4000)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_GradientPass(benchmark::State& state) {
  const auto kernel = state.range(0) == 0 ? learning::Mlp::Kernel::kPortable : learning::Mlp::Kernel::kAvx2;
  const auto cfg = control::PresetConfig(control::ControllerVariant::kNfq);
  learning::Mlp mlp(cfg.network);
  Random rng(3);
  mlp.InitializeRandom(rng);
  const int n = 4000;
  const learning::Mlp::RowMajorMatrixXf x = Eigen::MatrixXf::Random(cfg.network.inputs, n);
  const learning::Mlp::RowMajorMatrixXf target = Eigen::MatrixXf::Random(cfg.network.outputs, n);
  const learning::Mlp::RowMajorMatrixXf mask = Eigen::MatrixXf::Ones(cfg.network.outputs, n);
  learning::Mlp::Workspace ws;
  Eigen::VectorXf grad;
  for (auto _ : state) {
    mlp.SquaredErrorGradient(x, target, mask, 1.0f / n, ws, grad, kernel);
    benchmark::DoNotOptimize(grad.data());
  }
}
// The AVX2 pass only where it runs (not on the Pi).
BENCHMARK(BM_GradientPass)->Apply([](benchmark::internal::Benchmark* b) {
  b->Arg(0);
  if (learning::Mlp::KernelAvailable(learning::Mlp::Kernel::kAvx2)) b->Arg(1);
})->Unit(benchmark::kMicrosecond);

void DecideBenchmark(benchmark::State& state, control::ControllerConfig cfg) {
  cfg.min_transitions_to_train = 100000;  // the most ValidateControllerConfig allows: no retrain for 100000 steps
  ManualClock clock(FromCivil(2021, 1, 4, 8, 0));
  auto cycle = std::move(control::DecisionCycle::Create(cfg, "bench", nullptr, &clock)).value();
  control::Observation o;
  o.outdoor_c = 8;
  o.solar_w_m2 = 200;
  o.indoor_rh_pct = 45;
  o.indoor_c = 21.5;
  o.energy_kwh = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cycle->Step(o));
    clock.Advance(1);
  }
}
// 20000 steps of 1 s: within the first occupied hours of one day, so no retrain is ever due.
void BM_Decide(benchmark::State& state) { DecideBenchmark(state, control::ControllerConfig{}); }
BENCHMARK(BM_Decide)->Iterations(20000);
void BM_DecideAgent(benchmark::State& state) {
  DecideBenchmark(state, control::PresetConfig(control::ControllerVariant::kNfq));
}
BENCHMARK(BM_DecideAgent)->Iterations(20000);

void BM_Pmv(benchmark::State& state) {
  comfort::PmvInputs in;
  for (auto _ : state) {
    in.air_temp_c = in.air_temp_c > 25 ? 20 : in.air_temp_c + 0.01;
    benchmark::DoNotOptimize(comfort::ComputePmv(in));
  }
}
BENCHMARK(BM_Pmv);

}  // namespace
}  // namespace plugtherm

BENCHMARK_MAIN();
