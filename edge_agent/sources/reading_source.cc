#include "edge_agent/sources/reading_source.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace plugtherm::edge {
namespace {

class IioSource final : public ReadingSource {
 public:
  explicit IioSource(const ReadingSourceConfig& c) : path_(c.device + "/" + IioChannelFile(c.reading)) {}

  Result<Sample> Latest(int64_t now_s) override {
    std::ifstream in(path_);
    if (!in) return Status::IoError(fmt::format("{}: cannot read: {}", Describe(), std::strerror(errno)));
    std::string text;
    std::getline(in, text);
    char* end = nullptr;
    errno = 0;
    const double milli = std::strtod(text.c_str(), &end);
    if (text.empty() || end == text.c_str() || (*end != '\0' && *end != '\n') || errno != 0)
      return Status::InvalidArgument(fmt::format("{}: '{}' is not a number", Describe(), text));
    return Sample{milli / 1000.0, now_s};
  }
  Status Offer(const std::string&, const std::string&, int64_t) override { return Status::Ok(); }
  std::string Describe() const override { return "iio " + path_; }

 private:
  std::string path_;
};

class MqttSource final : public ReadingSource {
 public:
  explicit MqttSource(const ReadingSourceConfig& c) : topic_(c.topic), field_(c.field) {}

  Result<Sample> Latest(int64_t) override {
    if (!have_) return Status::NotFound(fmt::format("{}: no message yet", Describe()));
    return last_;
  }
  Status Offer(const std::string& topic, const std::string& payload, int64_t now_s) override {
    if (topic != topic_) return Status::Ok();
    auto v = NumberAtField(payload, field_);
    if (!v.ok()) return Status::InvalidArgument(fmt::format("{}: {}", Describe(), v.status().message()));
    last_ = {*v, now_s};
    have_ = true;
    return Status::Ok();
  }
  std::string topic() const override { return topic_; }
  std::string Describe() const override { return field_.empty() ? "mqtt " + topic_ : "mqtt " + topic_ + " " + field_; }

 private:
  std::string topic_, field_;
  Sample last_;
  bool have_ = false;
};

class ConstantSource final : public ReadingSource {
 public:
  explicit ConstantSource(double value) : value_(value) {}
  Result<Sample> Latest(int64_t now_s) override { return Sample{value_, now_s}; }
  Status Offer(const std::string&, const std::string&, int64_t) override { return Status::Ok(); }
  std::string Describe() const override { return fmt::format("constant {}", value_); }

 private:
  double value_;
};

}  // namespace

std::string IioChannelFile(control::Reading reading) {
  return reading == control::Reading::kIndoorRhPct ? "in_humidityrelative_input" : "in_temp_input";
}

Result<nlohmann::json> ValueAtField(const std::string& payload, const std::string& field) {
  nlohmann::json j = nlohmann::json::parse(payload, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) j = payload;
  std::stringstream path(field);
  std::string key;
  while (!field.empty() && std::getline(path, key, '.')) {
    if (!j.is_object() || !j.contains(key)) return Status::InvalidArgument(fmt::format("payload has no field '{}'", field));
    j = j[key];
  }
  return j;
}

Result<double> NumberAtField(const std::string& payload, const std::string& field) {
  if (nlohmann::json::parse(payload, nullptr, /*allow_exceptions=*/false).is_discarded())
    return Status::InvalidArgument("payload is not JSON");
  auto value = ValueAtField(payload, field);
  if (!value.ok()) return value.status();
  nlohmann::json j = std::move(value).value();
  // A JSON string holding a number too: Home Assistant states are strings ("21.5").
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0') return Status::InvalidArgument(fmt::format("'{}' is not a number", s));
    j = v;
  }
  if (!j.is_number()) return Status::InvalidArgument(fmt::format("field '{}' is not a number", field));
  const double v = j.get<double>();
  if (!std::isfinite(v)) return Status::InvalidArgument("the number is not finite");
  return v;
}

std::unique_ptr<ReadingSource> MakeSource(const ReadingSourceConfig& c) {
  switch (c.kind) {
    case SourceKind::kIio: return std::make_unique<IioSource>(c);
    case SourceKind::kMqtt: return std::make_unique<MqttSource>(c);
    case SourceKind::kConstant: return std::make_unique<ConstantSource>(c.value);
  }
  return nullptr;
}

}  // namespace plugtherm::edge
