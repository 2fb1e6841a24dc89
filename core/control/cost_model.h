// The paper's cost (eq. 3): c = tr * E_std + (1 - tr) * |PMV|_std, where both quantities are
// standardised by running scalers that have seen every completed transition so far.
#pragma once

#include "core/learning/running_scaler.h"

namespace plugtherm::control {

class CostModel {
 public:
  // tradeoff in [0, 1]: 0 optimises comfort only, 1 energy only.
  explicit CostModel(double tradeoff) : tradeoff_(tradeoff) {}

  void Observe(double energy_kwh, double abs_pmv) {
    energy_.Add(energy_kwh);
    abs_pmv_.Add(abs_pmv);
  }
  double Cost(double energy_kwh, double abs_pmv) const {
    return tradeoff_ * energy_.Standardise(energy_kwh) + (1.0 - tradeoff_) * abs_pmv_.Standardise(abs_pmv);
  }
  // The energy half alone: a step that uses energy but is not scored for comfort (a warm-up).
  double EnergyCost(double energy_kwh) const { return tradeoff_ * energy_.Standardise(energy_kwh); }
  double tradeoff() const { return tradeoff_; }
  void set_tradeoff(double tradeoff) { tradeoff_ = tradeoff; }
  const learning::RunningScaler& energy_scaler() const { return energy_; }
  const learning::RunningScaler& abs_pmv_scaler() const { return abs_pmv_; }

 private:
  double tradeoff_;
  learning::RunningScaler energy_;
  learning::RunningScaler abs_pmv_;
};

}  // namespace plugtherm::control
