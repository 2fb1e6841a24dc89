// The lowest temperature an empty (or switched-off) room is let fall to, as Nest's safety
// temperature: the edge agent's [safety] frost_protection_c default and the simulator's
// minimum indoor temperature while unoccupied (its energy counted).
#pragma once

namespace plugtherm::control {

inline constexpr double kDefaultFrostProtectionC = 7;

}  // namespace plugtherm::control
