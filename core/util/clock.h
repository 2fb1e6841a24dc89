// The time sources, injectable so tests and the simulator run on simulated time: Clock, the
// decision cycle's local time, and WallClock, the device's wall clock that the edge agent reads
// every wall time from (staleness, timers, the schedule when not in lockstep).
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>

namespace plugtherm {

// Seconds since the Unix epoch, local civil time of the zone (the controller's schedule and
// season are in local time; no time-zone arithmetic happens inside core/).
using LocalSeconds = int64_t;

struct CivilTime {
  int year, month, day, hour, minute, second;
  int day_of_year;  // 0-based
};

// Proleptic Gregorian calendar conversion, valid for any year after 1970.
CivilTime ToCivil(LocalSeconds t);
LocalSeconds FromCivil(int year, int month, int day, int hour = 0, int minute = 0, int second = 0);

class Clock {
 public:
  virtual ~Clock() = default;
  virtual LocalSeconds Now() const = 0;
};

class ManualClock final : public Clock {
 public:
  explicit ManualClock(LocalSeconds start) : now_(start) {}
  LocalSeconds Now() const override { return now_; }
  void Set(LocalSeconds t) { now_ = t; }
  void Advance(int64_t seconds) { now_ += seconds; }

 private:
  LocalSeconds now_;
};

class WallClock {
 public:
  virtual ~WallClock() = default;
  // Seconds since the Unix epoch (UTC).
  virtual int64_t UtcSeconds() const = 0;
  // The same instant in the device's local civil time.
  virtual LocalSeconds LocalNow() const = 0;
};

// The system's clock (std::chrono::system_clock) and time zone (localtime_r).
const WallClock& SystemWallClock();

// A wall clock that moves only when told, `utc_offset_s` ahead of UTC; safe to move from one
// thread while another reads it (a mutex: 64-bit atomics need libatomic on ARMv6).
class ManualWallClock final : public WallClock {
 public:
  explicit ManualWallClock(int64_t utc_s, int64_t utc_offset_s = 0) : utc_s_(utc_s), offset_s_(utc_offset_s) {}
  int64_t UtcSeconds() const override {
    std::lock_guard<std::mutex> lock(mu_);
    return utc_s_;
  }
  LocalSeconds LocalNow() const override { return UtcSeconds() + offset_s_; }
  void Advance(int64_t seconds) {
    std::lock_guard<std::mutex> lock(mu_);
    utc_s_ += seconds;
  }

 private:
  mutable std::mutex mu_;
  int64_t utc_s_;
  const int64_t offset_s_;
};

}  // namespace plugtherm
