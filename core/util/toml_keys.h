// Reads typed keys from one TOML table and remembers which keys were asked for, so a key that
// nobody reads (a typo) is reported by Finish(): a typo must not silently fall back to a
// default. The first bad value stops reading; its error names the file and the key (as
// 'key', or where.key when the table has a name such as "hvac" or "window[0]").
#pragma once

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <type_traits>
#include <vector>

#include "core/util/status.h"

namespace plugtherm {

class TomlKeys {
 public:
  TomlKeys(const toml::table& table, std::string file, std::string where = "")
      : table_(table), file_(std::move(file)), where_(std::move(where)) {}

  // Each reader sets `out` from `key` if the key is present and the table is good so far; a
  // missing key keeps `out` unless it is required, a wrong type or range is an error.
  void Number(const char* key, double& out, double lo = -std::numeric_limits<double>::infinity(),
              double hi = std::numeric_limits<double>::infinity(), bool required = false) {
    const toml::node* n = Find(key, required);
    if (n == nullptr) return;
    std::optional<double> v = n->value<double>();
    if (!v) return Fail(fmt::format("key {} must be a number", Name(key)));
    if (!(*v >= lo && *v <= hi)) return Fail(fmt::format("key {} = {} is outside {}..{}", Name(key), *v, lo, hi));
    out = *v;
  }
  template <typename Int>
  void Integer(const char* key, Int& out, double lo = static_cast<double>(std::numeric_limits<Int>::lowest()),
               double hi = static_cast<double>(std::numeric_limits<Int>::max())) {
    double v = static_cast<double>(out);
    Number(key, v, lo, hi);
    if (v != std::floor(v)) return Fail(fmt::format("key {} = {} must be a whole number", Name(key), v));
    // The type's maximum as a double rounds up to 2^digits, which the cast cannot hold.
    if (!(v < std::ldexp(1.0, std::numeric_limits<Int>::digits)))
      return Fail(fmt::format("key {} = {} is too large", Name(key), v));
    out = static_cast<Int>(v);
  }
  void String(const char* key, std::string& out, bool required = false) {
    const toml::node* n = Find(key, required);
    if (n == nullptr) return;
    auto v = n->value<std::string>();
    if (!v) return Fail(fmt::format("key {} must be a string", Name(key)));
    out = *v;
  }
  void Bool(const char* key, bool& out) {
    const toml::node* n = Find(key, false);
    if (n == nullptr) return;
    auto v = n->value<bool>();
    if (!v) return Fail(fmt::format("key {} must be true or false", Name(key)));
    out = *v;
  }
  void Numbers(const char* key, std::vector<double>& out) {
    ReadArray(key, out, "an array of numbers", [](const toml::node& e) { return e.value<double>(); });
  }
  // Positive layer widths (how wide a layer may be is the network's rule, learning::kMaxLayerWidth).
  void Widths(const char* key, std::vector<int>& out) {
    ReadArray(key, out, "an array of positive layer widths", [](const toml::node& e) -> std::optional<int> {
      auto x = e.value<int64_t>();
      if (!x || *x < 1 || *x > std::numeric_limits<int>::max()) return std::nullopt;
      return static_cast<int>(*x);
    });
  }
  // Any of the above, chosen by the type of `out`.
  template <typename T>
  void Get(const char* key, T& out) {
    if constexpr (std::is_same_v<T, std::string>) String(key, out);
    else if constexpr (std::is_same_v<T, bool>) Bool(key, out);
    else if constexpr (std::is_same_v<T, std::vector<int>>) Widths(key, out);
    else if constexpr (std::is_integral_v<T>) Integer(key, out);
    else Number(key, out);
  }
  // Whether the table has `key` (a reader still has to ask for it).
  bool Present(const char* key) const { return table_.get(key) != nullptr; }
  // A key read elsewhere (a sub-table).
  void Table(const char* key) { seen_.insert(key); }
  // An error of a value that has the right type but is not allowed.
  void Refuse(const char* key, const std::string& why) { Fail(fmt::format("key {} must be {}", Name(key), why)); }
  // The same, for a value whose own parser said what is wrong.
  void Invalid(const char* key, const std::string& what) { Fail(fmt::format("key {}: {}", Name(key), what)); }

  // The first error, else an error naming a key that no reader asked for, else Ok.
  Status Finish() const {
    if (!status_.ok()) return status_;
    for (const auto& [k, v] : table_)
      if (!seen_.count(std::string(k.str())))
        return Status::InvalidArgument(fmt::format("{}: unknown key {}", file_, Name(std::string(k.str()))));
    return Status::Ok();
  }

 private:
  std::string Name(const std::string& key) const { return where_.empty() ? "'" + key + "'" : where_ + "." + key; }
  const toml::node* Find(const char* key, bool required) {
    seen_.insert(key);
    if (!status_.ok()) return nullptr;
    const toml::node* n = table_.get(key);
    if (n == nullptr && required) Fail(fmt::format("{} is required", Name(key)));
    return n;
  }
  template <typename T, typename Convert>
  void ReadArray(const char* key, std::vector<T>& out, const char* what, Convert convert) {
    const toml::node* n = Find(key, false);
    if (n == nullptr) return;
    const toml::array* a = n->as_array();
    std::vector<T> values;
    if (a != nullptr)
      for (const toml::node& e : *a) {
        std::optional<T> v = convert(e);
        if (!v) return Fail(fmt::format("key {} must be {}", Name(key), what));
        values.push_back(*v);
      }
    if (a == nullptr || values.empty()) return Fail(fmt::format("key {} must be {}", Name(key), what));
    out = std::move(values);
  }
  void Fail(const std::string& why) {
    if (status_.ok()) status_ = Status::InvalidArgument(fmt::format("{}: {}", file_, why));
  }

  const toml::table& table_;
  std::string file_, where_;
  std::set<std::string> seen_;
  Status status_;
};

// Parses `path`; a syntax error names the file and line.
inline Result<toml::table> ParseTomlFile(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    return Status::InvalidArgument(fmt::format("{} line {}: {}", path, e.source().begin.line, e.description()));
  }
}

}  // namespace plugtherm
