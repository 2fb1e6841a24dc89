// Syntax checks for command-line values, applied before CLI11 converts them: a number must be a
// whole finite number as written (CLI11 alone reads "nan" and "inf" as doubles, "" as 0 and
// "-1" as 2^64-1 for an unsigned). Ranges are not checked here: each value's range lives in its
// config struct's Validate* function, which every entry path (flag, TOML, DDS) calls.
// Header-only: the programs link CLI11, the core library does not.
#pragma once

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/control/controller_config.h"

namespace plugtherm::cli {

// A finite decimal number ("21.5", "-3", "1e-2"); not "", "nan", "inf" or "0x10".
inline const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      errno = 0;
      const double v = text.empty() ? 0 : std::strtod(text.c_str(), &end);
      const bool hex = text.find_first_of("xX") != std::string::npos;
      if (text.empty() || end != text.c_str() + text.size() || hex || errno == ERANGE || !std::isfinite(v))
        return "'" + text + "' is not a finite number";
      return {};
    },
    "NUMBER", "finite number");

// A whole number >= 0 written in decimal digits only (a seed, a count); not "-1" or "1.5".
inline const CLI::Validator kCount(
    [](std::string& text) -> std::string {
      if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos)
        return "'" + text + "' is not a whole number 0..9999999999999999999";
      return {};
    },
    "COUNT", "whole number");

// A learning controller's name, by the one rule that parses it (control::ParseControllerVariant).
inline const CLI::Validator kControllerName(
    [](std::string& text) -> std::string {
      auto v = control::ParseControllerVariant(text);
      return v.ok() ? std::string() : v.status().message();
    },
    "CONTROLLER", "learning controller");

// A value that may not be empty (a folder, a name): "" would silently mean "none".
inline const CLI::Validator kNonEmpty([](std::string& text) -> std::string { return text.empty() ? "'' is empty" : std::string(); },
                                      "TEXT", "non-empty");

}  // namespace plugtherm::cli
