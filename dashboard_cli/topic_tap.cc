#include "dashboard_cli/topic_tap.h"

#include <fmt/format.h>

#include "core/dds/topics.h"
#include "dashboard_cli/message_json.h"

namespace plugtherm::dash {
namespace {

template <typename T>
Result<PollFunction> OpenAs(dds::Node& node, const std::string& zone) {
  auto reader = zone.empty() ? node.MakeReader<T>() : node.MakeZoneReader<T>(zone);
  if (!reader.ok()) return reader.status();
  auto r = std::make_shared<dds::Reader<T>>(*reader);
  return PollFunction([r](std::chrono::milliseconds timeout) {
    std::vector<nlohmann::json> out;
    r->Wait(timeout);
    T sample;
    while (r->Take(sample)) out.push_back(ToJson(sample));
    return out;
  });
}

}  // namespace

const std::vector<TopicInfo>& Topics() {
  static const std::vector<TopicInfo> topics = [] {
    std::vector<TopicInfo> all;
    dds::ForEachMessage([&all]<typename T>(std::type_identity<T>) {
      using Traits = dds::TopicTraits<T>;
      all.push_back({std::string(Traits::kShortName), std::string(Traits::kName), std::string(Traits::kType),
                     Traits::kQos, &OpenAs<T>});
    });
    return all;
  }();
  return topics;
}

Result<TopicInfo> FindTopic(const std::string& name) {
  std::string names;
  for (const TopicInfo& t : Topics()) {
    if (t.name == name || t.dds_topic == name) return t;
    names += (names.empty() ? "" : ", ") + t.name;
  }
  return Status::InvalidArgument(fmt::format("unknown topic '{}' (one of: {})", name, names));
}

Result<std::unique_ptr<TopicTap>> TopicTap::Open(dds::Node& node, const TopicInfo& t, const std::string& zone) {
  auto poll = t.open(node, zone);
  if (!poll.ok()) return poll.status();
  std::unique_ptr<TopicTap> tap(new TopicTap());
  tap->poll_ = std::move(poll).value();
  return tap;
}

std::vector<nlohmann::json> TopicTap::Poll(std::chrono::milliseconds timeout) { return poll_(timeout); }

}  // namespace plugtherm::dash
