// A --domain flag checked by the domain rule of domain.h (CLI11 runs it before converting).
// Header-only: the programs link CLI11, the core library does not.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <string>

#include "core/dds/domain.h"

namespace plugtherm::dds {

inline const CLI::Validator kDomainIdFlag(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const long v = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0') return "'" + text + "' is not a whole number";
      const Status s = ValidateDomainId(v, "");
      return s.ok() ? std::string() : s.message();
    },
    "DOMAIN", "DDS domain id");

}  // namespace plugtherm::dds
