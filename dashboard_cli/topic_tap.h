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
// Whether the writer of a zone's latest sample is alive (dds::Reader::WriterAlive).
using AliveFunction = std::function<bool(const std::string& zone)>;
struct TapFunctions {
  PollFunction poll;
  AliveFunction alive;
  AliveFunction late;  // dds::Reader::Late
};

// One row of dds::TopicTraits, and how to read its samples as JSON.
struct TopicInfo {
  std::string name;       // short name
  std::string dds_topic;  // plugtherm/...
  std::string type;       // IDL type
  dds::QosPreset qos;
  // `watch`: a reader that watches its writers' liveliness (dds::Node::MakeWatchReader), every zone.
  Result<TapFunctions> (*open)(dds::Node& node, const std::string& zone, bool watch);
};

const std::vector<TopicInfo>& Topics();
// The topic named `name`, or an error listing the names.
Result<TopicInfo> FindTopic(const std::string& name);

class TopicTap {
 public:
  static Result<std::unique_ptr<TopicTap>> Open(dds::Node& node, const TopicInfo& topic, const std::string& zone,
                                                bool watch = false);
  // Waits up to `timeout` for samples; returns those that arrived, in order.
  std::vector<nlohmann::json> Poll(std::chrono::milliseconds timeout);
  // Whether the process that wrote `zone`'s latest sample still asserts its liveliness: false
  // within its discovery lease of it being killed, frozen or cut off (dds::LinkTiming), and
  // before any sample.
  // A tap opened without `watch` always says false.
  bool ZoneWriterAlive(const std::string& zone) const { return fns_.alive(zone); }
  // Whether `zone`'s samples are overdue: a `watch` tap on a node with a command deadline, on
  // setpoint (dds::Reader::Late); any other says false.
  bool ZoneLate(const std::string& zone) const { return fns_.late(zone); }

 private:
  TapFunctions fns_;
};

}  // namespace plugtherm::dash
