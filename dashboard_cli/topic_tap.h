// A reader on any plugtherm topic by its short name (zone_state, setpoint, ...: the table of
// core/dds/topics.h) that yields samples as JSON, optionally for one zone only.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dds/dds_node.h"

namespace plugtherm::dash {

using PollFunction = std::function<std::vector<nlohmann::json>(std::chrono::milliseconds)>;

// One row of dds::TopicTraits, and how to read its samples as JSON.
struct TopicInfo {
  std::string name;       // short name
  std::string dds_topic;  // plugtherm/...
  std::string type;       // IDL type
  dds::QosPreset qos;
  Result<PollFunction> (*open)(dds::Node& node, const std::string& zone);
};

const std::vector<TopicInfo>& Topics();
// The topic named `name`, or an error listing the names.
Result<TopicInfo> FindTopic(const std::string& name);

class TopicTap {
 public:
  static Result<std::unique_ptr<TopicTap>> Open(dds::Node& node, const TopicInfo& topic, const std::string& zone);
  // Waits up to `timeout` for samples; returns those that arrived, in order.
  std::vector<nlohmann::json> Poll(std::chrono::milliseconds timeout);

 private:
  PollFunction poll_;
};

}  // namespace plugtherm::dash
