// plugtherm-dash's verbs, ros2-topic style. Each registers itself on the app; all share the
// domain and profile flags (and PLUGTHERM_DOMAIN_ID / FASTRTPS_DEFAULT_PROFILES_FILE).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>

#include "core/dds/dds_node.h"

namespace plugtherm::dash {

struct CommonOptions {
  int domain_id = 0;
  std::string profile;
  std::string link;      // dds::LinkTiming by name; empty: by the profile
  std::string security;  // DDS-Security folder, identity dash; empty: off
};

// `command_deadline_ms`: dds::NodeOptions's (0: none).
Result<std::unique_ptr<dds::Node>> OpenNode(const CommonOptions& o, int64_t command_deadline_ms = 0);

class TopicTap;
struct TopicInfo;
// A node and a tap on the topic `name` (for one zone, unless empty): what echo and hz read.
struct OpenedTap {
  std::unique_ptr<dds::Node> node;
  std::unique_ptr<TopicTap> tap;  // declared after the node: destroyed before it
  std::string dds_topic;
};
Result<OpenedTap> OpenTap(const CommonOptions& o, const std::string& name, const std::string& zone);
int Fail(const Status& s);

void RegisterList(CLI::App& app, const std::shared_ptr<CommonOptions>& common);
void RegisterEcho(CLI::App& app, const std::shared_ptr<CommonOptions>& common);
void RegisterHz(CLI::App& app, const std::shared_ptr<CommonOptions>& common);
void RegisterWatch(CLI::App& app, const std::shared_ptr<CommonOptions>& common);
void RegisterBook(CLI::App& app);

}  // namespace plugtherm::dash
