// What the learner measures of the house: how PMV moves over one control period, as a linear
// function of the set-point move and of what the sensors and the clock say (the hour stands
// for the sun and the occupants, PMV and the set-point for how far the room is from settling).
// Fitted by ridge least squares on the book's own transitions, so it needs no model of the
// building; the rule uses it to act on the PMV it predicts instead of the PMV it sees, which
// is what the rule alone lacks in the morning warm-up and the afternoon sun.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/control/transition.h"
#include "core/learning/q_model.h"
#include "core/util/clock.h"

namespace plugtherm::control {

struct ControllerConfig;

class ResponseModel {
 public:
  // Inputs: the move, a constant, PMV, the set-point, indoor minus set-point, outdoor, solar,
  // and one per hour of the day.
  static constexpr int kInputs = 7 + 24;

  bool trained() const { return trained_; }
  // PMV per degree of set-point move over one period (positive when trained).
  double gain() const { return w_[0]; }
  // The transitions it was fitted on: the book's up to this seq (0: none).
  int64_t fitted_up_to_seq() const { return fitted_up_to_seq_; }

  // PMV at the end of the period that starts at `now` with PMV `pmv`, set-point `setpoint_c`
  // in force before the move `action`, and sensor state `state`.
  double PredictNextPmv(const learning::StateVector& state, double pmv, double setpoint_c, Action action,
                        LocalSeconds now) const;

  // Fits on the controller's own (not manual) occupied transitions with seq <= up_to_seq,
  // within config.training_window_days of the last of them. Untrained when fewer than
  // kMinSamples are there, when the fit is not finite, or when the move's gain is not
  // positive (a move that does not warm the room is not something to act on).
  static ResponseModel Fit(const ControllerConfig& config, const std::vector<Transition>& transitions,
                           int64_t up_to_seq);
  static constexpr int kMinSamples = 200;

 private:
  bool trained_ = false;
  int64_t fitted_up_to_seq_ = 0;
  std::array<double, kInputs> w_{};
};

}  // namespace plugtherm::control
