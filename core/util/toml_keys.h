// Reads typed keys from one TOML table and remembers which keys were asked for, so a key that
// nobody reads (a typo) is reported by Finish(). The first bad value stops reading; its error
// names the file and the key.
#pragma once

#include <fmt/format.h>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <type_traits>
#include <vector>

#include "core/util/status.h"

namespace plugtherm {

class TomlKeys {
 public:
  TomlKeys(const toml::table& table, std::string file) : table_(table), file_(std::move(file)) {}

  // Sets `out` from `key` if the key is present and the file is good so far; a key of the
  // wrong type is an error. T: std::string, bool, std::vector<int> (widths 1..256) or a number.
  template <typename T>
  void Get(const char* key, T& out) {
    seen_.insert(key);
    const toml::node* n = table_.get(key);
    if (n == nullptr || !status_.ok()) return;
    if constexpr (std::is_same_v<T, std::string>) {
      auto v = n->value<std::string>();
      if (!v) return Fail(key, "a string");
      out = *v;
    } else if constexpr (std::is_same_v<T, bool>) {
      auto v = n->value<bool>();
      if (!v) return Fail(key, "true or false");
      out = *v;
    } else if constexpr (std::is_same_v<T, std::vector<int>>) {
      GetWidths(key, *n, out);
    } else {
      auto v = n->value<double>();
      if (!v) return Fail(key, "a number");
      out = static_cast<T>(*v);
    }
  }
  // An error of a value that has the right type but is not allowed.
  void Refuse(const char* key, const std::string& why) { Fail(key, why.c_str()); }
  const std::string& file() const { return file_; }

  // The first error, else an error naming a key that no Get asked for, else Ok.
  Status Finish() const {
    if (!status_.ok()) return status_;
    for (const auto& [k, v] : table_)
      if (!seen_.count(std::string(k.str())))
        return Status::InvalidArgument(fmt::format("{}: unknown key '{}'", file_, k.str()));
    return Status::Ok();
  }

 private:
  void GetWidths(const char* key, const toml::node& n, std::vector<int>& out) {
    const toml::array* a = n.as_array();
    std::vector<int> widths;
    if (a != nullptr)
      for (const toml::node& e : *a) {
        auto x = e.value<int64_t>();
        if (!x || *x < 1 || *x > 256) return Fail(key, "an array of layer widths 1..256");
        widths.push_back(static_cast<int>(*x));
      }
    if (a == nullptr || widths.empty()) return Fail(key, "an array of layer widths 1..256");
    out = std::move(widths);
  }
  void Fail(const char* key, const char* what) {
    if (status_.ok()) status_ = Status::InvalidArgument(fmt::format("{}: key '{}' must be {}", file_, key, what));
  }

  const toml::table& table_;
  std::string file_;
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
