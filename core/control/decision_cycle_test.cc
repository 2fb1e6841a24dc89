#include "core/control/decision_cycle.h"
#include "core/control/cycle_fixture_test.h"
#include "core/control/training_set.h"

#include <filesystem>
#include <gtest/gtest.h>

#include "core/storage/store_test_util.h"

namespace plugtherm::control {
namespace {

Observation Comfortable() {
  Observation o;
  o.outdoor_c = 8;
  o.solar_w_m2 = 100;
  o.indoor_rh_pct = 45;
  o.indoor_c = 22;
  o.energy_kwh = 0.1;
  return o;
}

using Fixture = CycleFixture;

TEST(DecisionCycle, RecordsOneTransitionPerOccupiedStep) {
  Fixture f;
  for (int i = 0; i < 10; ++i) f.Step(Comfortable());
  EXPECT_EQ(f.cycle->transitions().size(), 9u);
  EXPECT_EQ(f.cycle->transitions().front().seq, 1);
  EXPECT_EQ(f.cycle->transitions().back().seq, 9);
}

TEST(DecisionCycle, NaNReadingHoldsTheSetpointAndNamesTheField) {
  Fixture f;
  f.Step(Comfortable());
  const double before = f.cycle->setpoint_c();
  Observation bad = Comfortable();
  bad.indoor_c = NAN;
  const Decision d = f.Step(bad);
  EXPECT_EQ(d.source, SetpointSource::kHold);
  EXPECT_EQ(d.setpoint_c, before);
  EXPECT_FALSE(d.input_status.ok());
  EXPECT_NE(d.input_status.message().find("indoor_c"), std::string::npos);
  EXPECT_EQ(f.cycle->stats().rejected_readings, 1);
  // The step after the bad reading cannot close a transition from it.
  f.Step(Comfortable());
  EXPECT_EQ(f.cycle->transitions().size(), 0u);
}

// A person's set-point is kept in the chain (transitions stay contiguous, the next one starts
// where it ended) but marked, and neither the TD error nor a training sample comes from it.
TEST(DecisionCycle, ManualStepsAreRecordedMarkedAndNotLearnt) {
  Fixture f;
  f.Step(Comfortable());
  Decision d = f.cycle->StepManual(Comfortable(), 24.5);
  f.clock.Advance(600);
  EXPECT_EQ(d.source, SetpointSource::kManual);
  EXPECT_EQ(d.setpoint_c, 24.5);
  EXPECT_TRUE(d.hvac_on);
  const int64_t td_before = f.cycle->stats().td_count;
  f.cycle->StepManual(Comfortable(), 99);  // clamped to the bounds
  f.clock.Advance(600);
  EXPECT_EQ(f.cycle->setpoint_c(), f.cycle->config().bounds.max_c);
  EXPECT_EQ(f.cycle->stats().td_count, td_before);  // the manual transition was not evaluated
  f.Step(Comfortable());
  const auto& ts = f.cycle->transitions();
  ASSERT_EQ(ts.size(), 3u);
  EXPECT_FALSE(ts[0].manual);
  EXPECT_TRUE(ts[1].manual);
  EXPECT_EQ(ts[1].setpoint_c, 24.5);
  EXPECT_TRUE(ts[2].manual);
  EXPECT_EQ(ts[1].next_state, ts[2].state);
  const CostModel cost = ReplayCostModel(ts, 0.5);
  EXPECT_EQ(BuildTrainingSet(ts, cost, f.cycle->config()).size(), 1u);
}

TEST(DecisionCycle, TradeoffChangesLiveAndIsChecked) {
  Fixture f;
  EXPECT_FALSE(f.cycle->SetTradeoff(1.5).ok());
  EXPECT_FALSE(f.cycle->SetTradeoff(NAN).ok());
  ASSERT_TRUE(f.cycle->SetTradeoff(0.2).ok());
  EXPECT_EQ(f.cycle->config().tradeoff, 0.2);
}

TEST(DecisionCycle, ImpossibleReadingsAreRejected) {
  Fixture f;
  for (auto set : std::initializer_list<void (*)(Observation&)>{
           [](Observation& o) { o.indoor_rh_pct = 140; }, [](Observation& o) { o.energy_kwh = -1; },
           [](Observation& o) { o.solar_w_m2 = INFINITY; }, [](Observation& o) { o.outdoor_c = 300; }}) {
    Observation o = Comfortable();
    set(o);
    EXPECT_FALSE(f.Step(o).input_status.ok());
  }
}

TEST(DecisionCycle, TerminalTriggersRetrainAndFailsafe) {
  ControllerConfig cfg;
  cfg.min_transitions_to_train = 1;
  Fixture f(cfg);
  Observation warm = Comfortable();
  f.Step(warm);
  f.Step(warm);
  warm.indoor_c = 29;  // |PMV| jumps past 0.75 with winter clothing
  const Decision d = f.Step(warm);
  EXPECT_TRUE(d.terminal);
  EXPECT_TRUE(d.retrained);
  EXPECT_EQ(d.source, SetpointSource::kFailsafe);
  EXPECT_EQ(d.action, Action::kDecrease);
  EXPECT_EQ(f.cycle->stats().terminal_events, 1);
}

TEST(DecisionCycle, UnoccupiedTurnsHvacOffAndClosesTheLastTransition) {
  Fixture f;
  f.clock.Set(FromCivil(2021, 1, 4, 20, 50));
  EXPECT_TRUE(f.Step(Comfortable()).hvac_on);
  const Decision d = f.Step(Comfortable());  // 21:00
  EXPECT_FALSE(d.hvac_on);
  EXPECT_EQ(d.source, SetpointSource::kUnoccupied);
  EXPECT_TRUE(d.transition_recorded);
  EXPECT_EQ(f.cycle->transitions().size(), 1u);
}

// A home's week: the weekend is occupied at noon, a weekday is not; a presence sensor that knows
// wins over the schedule both ways, and warm-up follows the schedule whatever it says.
TEST(DecisionCycle, TheWeekAndThePresenceSensorSayWhoIsHome) {
  ControllerConfig config = PresetConfig(ControllerVariant::kPmvRule);
  config.occupancy = *WeekSchedule::Parse("mon-fri 07-09 17-23; sat-sun 08-23");
  config.precondition_hours = 2;
  config.learn_warm_up = false;  // all the hours (WarmUpLead.* test the learnt start)
  Fixture f(config);
  Observation o = Comfortable();
  const auto at = [&](int day, int hour, std::optional<bool> present) {
    f.clock.Set(FromCivil(2021, 1, day, hour, 0));
    o.present = present;
    return f.cycle->Step(o);
  };
  EXPECT_FALSE(at(4, 12, std::nullopt).hvac_on) << "Monday noon: at work";
  EXPECT_TRUE(at(9, 12, std::nullopt).hvac_on) << "Saturday noon: at home";
  EXPECT_EQ(at(9, 12, std::nullopt).source, SetpointSource::kRule);
  const Decision early = at(11, 12, true);  // Monday, home ill
  EXPECT_TRUE(early.hvac_on);
  EXPECT_EQ(early.source, SetpointSource::kRule);
  const Decision away = at(16, 12, false);  // Saturday, away for the weekend
  EXPECT_FALSE(away.hvac_on);
  EXPECT_EQ(away.source, SetpointSource::kUnoccupied);
  EXPECT_EQ(at(18, 5, false).source, SetpointSource::kWarmUp) << "the schedule says they come at 07";
  EXPECT_TRUE(at(18, 7, std::nullopt).hvac_on);
}

// precondition_hours: in the hours before occupancy the heat pump runs, at the set-point the last
// morning settled on (an hour in), and nothing is learnt from the empty rooms.
TEST(DecisionCycle, WarmsUpBeforeOccupancyToWhereTheLastMorningSettled) {
  ControllerConfig config = PresetConfig(ControllerVariant::kPmvRule);
  config.precondition_hours = 2;
  config.learn_warm_up = false;  // all the hours (WarmUpLead.* test the learnt start)
  Fixture f(config);
  Observation cold = Comfortable();
  cold.indoor_c = 18;  // the rule raises the set-point this first morning
  for (int i = 0; i < 6; ++i) f.Step(cold);  // 06:00 .. 06:50
  const double morning_c = f.cycle->transitions().back().setpoint_c;
  EXPECT_GT(morning_c, config.initial_setpoint_c) << "the rule did not move: the test shows nothing";
  f.clock.Set(FromCivil(2021, 1, 4, 19, 0));
  Observation warm = Comfortable();
  warm.indoor_c = 26;  // and lowers it by the evening
  for (int i = 0; i < 12; ++i) f.Step(warm);
  ASSERT_LT(f.cycle->setpoint_c(), morning_c);
  const size_t learnt = f.cycle->transitions().size();
  for (const auto& [hour, on] : {std::pair{2, false}, {3, false}, {4, true}, {5, true}}) {
    f.clock.Set(FromCivil(2021, 1, 5, hour, 30));
    const Decision d = f.cycle->Step(cold);
    EXPECT_EQ(d.hvac_on, on) << hour;
    EXPECT_EQ(d.source, on ? SetpointSource::kWarmUp : SetpointSource::kUnoccupied) << hour;
    if (on) EXPECT_EQ(d.setpoint_c, morning_c) << hour;
  }
  EXPECT_EQ(f.cycle->transitions().size(), learnt) << "a warm-up step was learnt from";
  ControllerConfig off = PresetConfig(ControllerVariant::kPmvRule);
  EXPECT_EQ(off.precondition_hours, 4) << "the product's default";
  EXPECT_TRUE(off.learn_warm_up) << "the product's default";
  off.precondition_hours = 0;
  EXPECT_EQ(PresetConfig(ControllerVariant::kNfqPaper).precondition_hours, 0) << "the paper's";
  Fixture g(off);
  g.clock.Set(FromCivil(2021, 1, 5, 5, 30));
  EXPECT_FALSE(g.cycle->Step(cold).hvac_on) << "without precondition_hours the rooms stay off until occupancy";
}

TEST(DecisionCycle, SetpointStaysInBoundsWhateverHappens) {
  ControllerConfig cfg;
  cfg.exploration.initial_epsilon = 1.0;
  cfg.exploration.floor = 1.0;  // always explore: a random walk on the set-point
  Fixture f(cfg);
  Random rng(3);
  for (int i = 0; i < 2000; ++i) {
    Observation o = Comfortable();
    o.indoor_c = rng.Uniform(10, 35);
    if (i % 97 == 0) o.indoor_c = NAN;
    const Decision d = f.Step(o);
    ASSERT_GE(d.setpoint_c, 20.0);
    ASSERT_LE(d.setpoint_c, 27.0);
  }
}

TEST(DecisionCycle, ReopenedBookContinuesSequenceAndModel) {
  const auto path = (std::filesystem::temp_directory_path() / ("plugtherm_cycle_" + std::to_string(getpid()) + ".db")).string();
  std::filesystem::remove(path);
  ControllerConfig cfg;
  cfg.min_transitions_to_train = 1;
  {
    auto book = storage::TransitionsBook::Open(path);
    ASSERT_TRUE(book.ok());
    Fixture f(cfg, book->get());
    for (int i = 0; i < 20; ++i) f.Step(Comfortable());
  }
  auto book = storage::TransitionsBook::Open(path);
  ASSERT_TRUE(book.ok());
  Fixture f(cfg, book->get());
  EXPECT_EQ(f.cycle->transitions().size(), 19u);
  EXPECT_EQ(f.cycle->stats().retrains, 1);
  f.Step(Comfortable());
  f.Step(Comfortable());
  EXPECT_EQ(f.cycle->transitions().back().seq, 20);
  EXPECT_EQ(*(*book)->Count("z1"), 20);
  std::filesystem::remove(path);
}

// A book that refuses a write (here: another writer holds it past the busy timeout; on a device
// a full disk) must not keep a hole once it accepts writes again.
TEST(DecisionCycle, TransitionsTheBookRefusedAreWrittenWithTheNextOne) {
  const std::string path = storage::testutil::TempPath("cycle_refused");
  auto book = storage::TransitionsBook::Open(path, {storage::OpenMode::kReadWrite, 20});
  ASSERT_TRUE(book.ok());
  Fixture f({}, book->get());
  f.Step(Comfortable());
  {
    storage::testutil::ExclusiveLock lock(path);
    for (int i = 0; i < 2; ++i) {
      const Decision d = f.Step(Comfortable());
      EXPECT_TRUE(d.transition_recorded);
      EXPECT_FALSE(d.storage_status.ok());
    }
  }
  EXPECT_EQ(*(*book)->Count("z1"), 0);
  const Decision d = f.Step(Comfortable());
  EXPECT_TRUE(d.storage_status.ok()) << d.storage_status.ToString();
  EXPECT_EQ(*(*book)->Count("z1"), 3);
  EXPECT_TRUE((*book)->Gaps("z1")->empty());
  EXPECT_EQ(*(*book)->ContiguousSeq("z1"), 3);
  std::filesystem::remove(path);
}

// A second cycle created on the same book and given the first one's saved state (and model)
// decides exactly as the first one goes on to: exploration, random draws, the pending
// transition, the guard's hold and the retrain day all resume.
// The TD error is measured against the target the model was trained toward (centred by the
// batch's bootstrap bias and clamped to its range), not against the raw bootstrap: with Q = 1000
// everywhere the raw target would be about gamma * 1000.
TEST(DecisionCycle, TdErrorsFollowTheTrainedTarget) {
  ControllerConfig cfg;
  cfg.min_transitions_to_train = 100000;  // the model below stays
  Fixture f(cfg);
  for (int i = 0; i < 20; ++i) f.Step(Comfortable());
  learning::QModel model(cfg.network);
  model.mlp().parameters().setZero();
  model.mlp().parameters().tail(cfg.network.outputs).setConstant(1000);
  f.cycle->SetModel(model, 1, static_cast<int64_t>(f.cycle->transitions().size()));
  const learning::TargetFrame& frame = f.cycle->target_frame();
  EXPECT_GT(frame.centre, 990);
  const Decision d = f.Step(Comfortable());
  ASSERT_TRUE(d.transition_recorded);
  EXPECT_GE(d.td_error + 1000, frame.lowest);
  EXPECT_LE(d.td_error + 1000, frame.highest);
  EXPECT_LT(d.td_error, -990);
}

TEST(DecisionCycle, SavedStateResumesBitForBit) {
  ControllerConfig cfg;
  cfg.min_transitions_to_train = 4;
  auto book = storage::TransitionsBook::Open(":memory:");
  ASSERT_TRUE(book.ok());
  Fixture a(cfg, book->get());
  auto reading = [](int i) {
    Observation o = Comfortable();
    o.indoor_c = 19 + (i * 7 % 9);  // past the comfort limit now and then: terminals, guard
    return o;
  };
  int i = 0, explorations = 0;
  for (; i < 200; ++i) explorations += a.Step(reading(i)).source == SetpointSource::kExploration;
  ASSERT_GT(a.cycle->stats().retrains, 1);
  ASSERT_GT(explorations, 0);
  Fixture b(cfg, book->get());
  b.clock.Set(a.clock.Now());
  auto record = StateRecord::Parse(a.cycle->SaveState().text());
  ASSERT_TRUE(record.ok());
  ASSERT_TRUE(b.cycle->RestoreState(*record).ok());
  b.cycle->SetModel(a.cycle->model(), a.cycle->model_version(), a.cycle->model_trained_up_to_seq());
  for (int j = i; j < i + 300; ++j) {
    const Decision da = a.Step(reading(j));
    const Decision db = b.Step(reading(j));
    ASSERT_EQ(da.setpoint_c, db.setpoint_c) << "step " << j;
    ASSERT_EQ(da.source, db.source) << "step " << j;
    ASSERT_EQ(da.epsilon, db.epsilon) << "step " << j;
    ASSERT_EQ(std::isnan(da.td_error), std::isnan(db.td_error)) << "step " << j;
    if (!std::isnan(da.td_error)) {
      ASSERT_EQ(da.td_error, db.td_error) << "step " << j;
    }
  }
  EXPECT_EQ(a.cycle->stats().retrains, b.cycle->stats().retrains);
  EXPECT_EQ(a.cycle->stats().terminal_events, b.cycle->stats().terminal_events);
  EXPECT_EQ(a.cycle->stats().td_squared_sum, b.cycle->stats().td_squared_sum);
  EXPECT_EQ(a.cycle->model_version(), b.cycle->model_version());
}

TEST(DecisionCycle, StateThatDoesNotFollowTheBookIsRefused) {
  Fixture a;
  for (int i = 0; i < 10; ++i) a.Step(Comfortable());
  Fixture fresh;  // no book: it continues at seq 1, the state at seq 10
  auto record = StateRecord::Parse(a.cycle->SaveState().text());
  ASSERT_TRUE(record.ok());
  const Status s = fresh.cycle->RestoreState(*record);
  EXPECT_EQ(s.code(), Status::Code::kCorruption);
  EXPECT_NE(s.message().find("seq"), std::string::npos) << s.message();
  auto damaged = StateRecord::Parse("cycle.epsilon nope\n");
  ASSERT_TRUE(damaged.ok());
  EXPECT_FALSE(fresh.cycle->RestoreState(*damaged).ok());
  EXPECT_EQ(fresh.cycle->transitions().size(), 0u);
}

TEST(DecisionCycle, SameSeedSameDecisions) {
  auto run = [](uint64_t seed) {
    ControllerConfig cfg;
    cfg.seed = seed;
    Fixture f(cfg);
    std::vector<double> sps;
    for (int i = 0; i < 200; ++i) {
      Observation o = Comfortable();
      o.indoor_c = 20 + (i % 7);
      sps.push_back(f.Step(o).setpoint_c);
    }
    return sps;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(DecisionCycle, RejectsBadConfiguration) {
  ManualClock clock(0);
  ControllerConfig cfg;
  cfg.tradeoff = 1.5;
  auto r = DecisionCycle::Create(cfg, "z", nullptr, &clock);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("tradeoff"), std::string::npos);
  cfg = {};
  cfg.nfq.weight_decay = -0.1;
  r = DecisionCycle::Create(cfg, "z", nullptr, &clock);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("weight_decay"), std::string::npos);
  cfg = {};
  cfg.nfq.epochs = 0;
  r = DecisionCycle::Create(cfg, "z", nullptr, &clock);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("nfq_epochs"), std::string::npos);
  cfg = {};
  cfg.network = learning::MlpShape{4, {10}, 2};
  EXPECT_FALSE(DecisionCycle::Create(cfg, "z", nullptr, &clock).ok());
}

}  // namespace
}  // namespace plugtherm::control

namespace plugtherm::control {
namespace {

// The cheap side follows the device's last reported direction, through idle steps and a restart
// (the state record keeps it), and back when the device heats again.
TEST(DecisionCycle, TheRuleRemembersWhichWayTheDeviceWorks) {
  ControllerConfig cfg = PresetConfig(ControllerVariant::kPmvRule);
  cfg.tradeoff = 1;
  cfg.learn_warm_up = false;
  auto book = storage::TransitionsBook::Open(":memory:");
  ASSERT_TRUE(book.ok());
  Fixture a(cfg, book->get());
  Observation o = Comfortable();
  o.cooling = true;
  EXPECT_EQ(a.Step(o).action, Action::kIncrease) << "cooled in January at tr = 1: warm up to save cooling";
  o.cooling.reset();
  EXPECT_EQ(a.Step(o).action, Action::kIncrease) << "an idle step keeps the last direction";
  Fixture b(cfg, book->get());
  b.clock.Set(a.clock.Now());
  auto record = StateRecord::Parse(a.cycle->SaveState().text());
  ASSERT_TRUE(record.ok());
  const Status restored = b.cycle->RestoreState(*record);
  ASSERT_TRUE(restored.ok()) << restored.ToString();
  EXPECT_EQ(b.Step(o).action, Action::kIncrease) << "the direction survives a restart";
  o.cooling = false;
  EXPECT_EQ(b.Step(o).action, Action::kDecrease) << "heating again: the cold side is cheap";
}

}  // namespace
}  // namespace plugtherm::control
