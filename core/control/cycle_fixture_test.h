// Test helper: a decision cycle on a manual clock that starts at 06:00 on a January Monday and
// advances one period after every step.
#pragma once

#include <gtest/gtest.h>

#include "core/control/decision_cycle.h"

namespace plugtherm::control {

struct CycleFixture {
  ManualClock clock{FromCivil(2021, 1, 4, 6, 0)};
  std::unique_ptr<DecisionCycle> cycle;
  explicit CycleFixture(ControllerConfig cfg = {}, storage::TransitionsBook* book = nullptr) {
    auto c = DecisionCycle::Create(std::move(cfg), "z1", book, &clock);
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    cycle = std::move(c).value();
  }
  Decision Step(const Observation& o) {
    Decision d = cycle->Step(o);
    clock.Advance(600);
    return d;
  }
};

}  // namespace plugtherm::control
