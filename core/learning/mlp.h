// A small multilayer perceptron on Eigen, float32, evaluated and differentiated in batches.
//
// Hidden layers use tanh, the output layer is linear (Q values of standardised costs can be
// negative and exceed 1, which a sigmoid output cannot represent). All parameters live in one
// flat vector so that Rprop and serialisation treat them uniformly; layer l's weight matrix
// (fan_out x fan_in, column-major) is followed by its bias vector.
// Samples are columns: a batch of N inputs is an (inputs x N) matrix.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/util/random.h"

namespace plugtherm::learning {

// The widest layer any network may have: the controller's settings, the model codec and
// ForwardOne's stack buffers all take it from here.
inline constexpr int kMaxLayerWidth = 256;

struct MlpShape {
  int inputs = 4;
  std::vector<int> hidden = {10, 10};
  int outputs = 3;

  // Layer widths from input to output: {inputs, hidden..., outputs}.
  std::vector<int> Widths() const;
  Eigen::Index ParameterCount() const;
  bool operator==(const MlpShape&) const = default;
};

class Mlp {
 public:
  explicit Mlp(MlpShape shape);

  const MlpShape& shape() const { return shape_; }
  Eigen::VectorXf& parameters() { return params_; }
  const Eigen::VectorXf& parameters() const { return params_; }

  // Weights uniform in +-1/sqrt(fan_in) (biases zero), from the seeded source.
  void InitializeRandom(Random& rng);

  // Outputs for a batch: (outputs x N).
  Eigen::MatrixXf Forward(const Eigen::MatrixXf& inputs) const;
  // The same outputs, bit for bit, into `outputs`, with the hidden layers in `buffers`: a caller
  // that evaluates batches of one size again and again (a retrain's Q iterations) allocates once.
  struct ForwardBuffers {
    Eigen::MatrixXf even, odd;
  };
  void Forward(const Eigen::MatrixXf& inputs, ForwardBuffers& buffers, Eigen::MatrixXf& outputs) const;
  // Outputs for one sample, without heap allocation (layers up to kMaxLayerWidth wide).
  void ForwardOne(const float* input, float* output) const;
  // ForwardOne of `count` samples that differ in their last input only (an action as an input):
  // input[0..inputs-2] are shared, last[i] is sample i's last input, outputs go to
  // output[i * outputs ..]. The first layer's shared part is summed once; each sample gets the
  // same bits as ForwardOne, whose sums run in the same order.
  void ForwardOneVaryingLast(const float* input, const float* last, int count, float* output) const;

  // Gradient, with respect to every parameter, of
  //   L = scale / 2 * sum over samples j and outputs o of mask(o, j) * (y(o, j) - targets(o, j))^2
  // where y = Forward(inputs); mask holds 0 or 1. Inputs, targets and mask are row-major, each
  // row's samples side by side, as a block reads them (the caller converts once for its many
  // epochs). The batch is walked a block of samples at a time, forward and back through every
  // layer while the block's activations are in the L1 cache; each gradient entry sums its block
  // contributions in a fixed order, so the result does not depend on the machine's vector width.
  struct Workspace {
    std::vector<float> activations;  // a step's (one or two blocks) of every layer, input included
    std::vector<float> deltas;       // dL/dz of every layer's output, same layout
    std::vector<float> partial_sums;
  };
  using RowMajorMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // The instruction set the gradient's loops are compiled for. kBest is AVX2 on an x86-64 host
  // that has it, else the portable build (SSE2 on x86-64, NEON or scalar on ARM). AVX2 is used
  // without FMA, and the order of every sum is fixed, so all kernels give the same bits: a model
  // trained on the gateway equals the one the Pi would train.
  enum class Kernel { kBest, kPortable, kAvx2 };
  static bool KernelAvailable(Kernel kernel);
  void SquaredErrorGradient(const RowMajorMatrixXf& inputs, const RowMajorMatrixXf& targets,
                            const RowMajorMatrixXf& mask, float scale, Workspace& ws,
                            Eigen::VectorXf& parameter_gradient, Kernel kernel = Kernel::kBest) const;

 private:
  struct LayerView {
    Eigen::Index weight_offset, bias_offset;
    int fan_in, fan_out;
  };
  Eigen::Map<const Eigen::MatrixXf> Weights(const LayerView& l) const;
  // ForwardOne from layer `first` on, `input` the activations entering it.
  void ForwardLayers(size_t first, const float* input, float* output) const;
  Eigen::Map<const Eigen::VectorXf> Bias(const LayerView& l) const;

  MlpShape shape_;
  std::vector<LayerView> layers_;
  Eigen::VectorXf params_;
};

}  // namespace plugtherm::learning
