#include "dashboard_cli/topic_tap.h"

#include <fmt/format.h>
#include <map>

#include "core/dds/topics.h"
#include "dashboard_cli/message_json.h"

namespace plugtherm::dash {
namespace {

template <typename T>
Result<TapFunctions> OpenAs(dds::Node& node, const std::string& zone, bool watch) {
  auto reader = watch ? node.MakeWatchReader<T>() : zone.empty() ? node.MakeReader<T>() : node.MakeZoneReader<T>(zone);
  if (!reader.ok()) return reader.status();
  auto r = std::make_shared<dds::Reader<T>>(*reader);
  auto writers = std::make_shared<std::map<std::string, std::string>>();  // zone -> its latest sample's writer
  PollFunction poll = [r, writers](std::chrono::milliseconds timeout) {
    std::vector<nlohmann::json> out;
    r->Wait(timeout);
    T sample;
    std::string writer;
    while (r->Take(sample, writer)) {
      (*writers)[sample.zone_id()] = writer;
      out.push_back(ToJson(sample));
    }
    return out;
  };
  AliveFunction alive = [r, writers](const std::string& z) {
    auto it = writers->find(z);
    return it != writers->end() && r->WriterAlive(it->second);
  };
  AliveFunction late = [r](const std::string& z) { return r->Late(z); };
  return TapFunctions{std::move(poll), std::move(alive), std::move(late)};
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

Result<std::unique_ptr<TopicTap>> TopicTap::Open(dds::Node& node, const TopicInfo& t, const std::string& zone, bool watch) {
  auto fns = t.open(node, zone, watch);
  if (!fns.ok()) return fns.status();
  std::unique_ptr<TopicTap> tap(new TopicTap());
  tap->fns_ = std::move(fns).value();
  return tap;
}

std::vector<nlohmann::json> TopicTap::Poll(std::chrono::milliseconds timeout) { return fns_.poll(timeout); }

}  // namespace plugtherm::dash
