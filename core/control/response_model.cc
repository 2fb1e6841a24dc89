#include "core/control/response_model.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/control/controller_config.h"
#include "core/control/training_set.h"

namespace plugtherm::control {
namespace {

// Ridge strength: keeps the hours seldom seen (and the constant beside the hour columns)
// from taking large weights; small beside a window's thousands of samples.
constexpr double kRidge = 1.0;
// Below this gain (PMV per degree over one period) a move is not trusted to act on.
constexpr double kMinGain = 0.02;

double Delta(Action a) { return a == Action::kIncrease ? 1.0 : a == Action::kDecrease ? -1.0 : 0.0; }

using Inputs = std::array<double, ResponseModel::kInputs>;

Inputs MakeInputs(const learning::StateVector& state, double pmv, double setpoint_c, Action action, LocalSeconds now) {
  Inputs x{};
  x[0] = Delta(action);
  x[1] = 1.0;
  x[2] = pmv;
  x[3] = (setpoint_c - 23.0) / 3.0;
  x[4] = static_cast<double>(state[3]) - setpoint_c;
  x[5] = static_cast<double>(state[0]) / 10.0;
  x[6] = static_cast<double>(state[1]) / 500.0;
  x[7 + ToCivil(now).hour] = 1.0;
  return x;
}

}  // namespace

double ResponseModel::PredictNextPmv(const learning::StateVector& state, double pmv, double setpoint_c, Action action,
                                     LocalSeconds now) const {
  const Inputs x = MakeInputs(state, pmv, setpoint_c, action, now);
  double change = 0;
  for (int i = 0; i < kInputs; ++i) change += w_[static_cast<size_t>(i)] * x[static_cast<size_t>(i)];
  return pmv + change;
}

ResponseModel ResponseModel::Fit(const ControllerConfig& config, const std::vector<Transition>& transitions,
                                 int64_t up_to_seq) {
  ResponseModel m;
  m.fitted_up_to_seq_ = up_to_seq;
  size_t end = 0;
  while (end < transitions.size() && transitions[end].seq <= up_to_seq) ++end;
  if (end == 0) return m;
  const LocalSeconds from = config.training_window_days > 0
                                ? transitions[end - 1].step_time - static_cast<int64_t>(config.training_window_days) * 86400
                                : std::numeric_limits<LocalSeconds>::min();
  Eigen::Matrix<double, kInputs, kInputs> a = Eigen::Matrix<double, kInputs, kInputs>::Zero();
  Eigen::Matrix<double, kInputs, 1> b = Eigen::Matrix<double, kInputs, 1>::Zero();
  int n = 0;
  for (size_t i = 0; i < end; ++i) {
    const Transition& t = transitions[i];
    if (t.manual || t.step_time < from || !config.IsOccupied(t.step_time)) continue;
    const Inputs x = MakeInputs(t.state, t.pmv, SetpointBefore(config, t), t.action, t.step_time);
    const Eigen::Map<const Eigen::Matrix<double, kInputs, 1>> v(x.data());
    a.noalias() += v * v.transpose();
    b.noalias() += v * (t.next_pmv - t.pmv);
    ++n;
  }
  if (n < kMinSamples) return m;
  a.diagonal().array() += kRidge;
  const Eigen::Matrix<double, kInputs, 1> w = a.ldlt().solve(b);
  if (!w.allFinite() || !(w[0] >= kMinGain)) return m;
  for (int i = 0; i < kInputs; ++i) m.w_[static_cast<size_t>(i)] = w[i];
  m.trained_ = true;
  return m;
}

}  // namespace plugtherm::control
