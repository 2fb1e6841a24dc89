// BM_FannRetrain/N: the library a user would otherwise pick, on the work of BM_NfqRetrain/N:
// FANN 2.2 (Debian's libfann-dev, single precision), the same 4-10-10-3 network (tanh hidden
// units, linear outputs), batch iRprop- (FANN_TRAIN_RPROP) for 200 epochs (8 Q iterations x 25)
// over N samples. FANN fits all three outputs where NFQ masks two, and computes no Bellman
// targets; both favour FANN.
#include <benchmark/benchmark.h>
#include <floatfann.h>

#include "core/util/random.h"

namespace plugtherm {
namespace {

constexpr int kEpochs = 200;

void BM_FannRetrain(benchmark::State& state) {
  const auto n = static_cast<unsigned>(state.range(0));
  Random rng(17);
  fann_train_data* data = fann_create_train(n, 4, 3);
  for (unsigned i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) data->input[i][k] = static_cast<float>(rng.Uniform(-2, 2));
    for (int o = 0; o < 3; ++o) data->output[i][o] = static_cast<float>(rng.Uniform(-1, 1));
  }
  for (auto _ : state) {
    fann* ann = fann_create_standard(4, 4, 10, 10, 3);
    fann_set_activation_function_hidden(ann, FANN_SIGMOID_SYMMETRIC);
    fann_set_activation_function_output(ann, FANN_LINEAR);
    fann_set_training_algorithm(ann, FANN_TRAIN_RPROP);
    fann_randomize_weights(ann, -0.5f, 0.5f);
    float mse = 0;
    for (int e = 0; e < kEpochs; ++e) mse = fann_train_epoch(ann, data);
    benchmark::DoNotOptimize(mse);
    fann_destroy(ann);
  }
  fann_destroy_train(data);
}
BENCHMARK(BM_FannRetrain)->Arg(4000)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
}  // namespace plugtherm
