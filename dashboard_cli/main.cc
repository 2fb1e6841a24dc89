// plugtherm-dash: see and inspect the live system.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/dds/domain_flag.h"
#include "core/dds/security.h"
#include "core/util/zone_id.h"
#include "dashboard_cli/commands.h"
#include "dashboard_cli/topic_tap.h"
#include "plugtherm/version.h"
#include "core/util/console.h"

namespace plugtherm::dash {

Result<std::unique_ptr<dds::Node>> OpenNode(const CommonOptions& o, int64_t command_deadline_ms) {
  return dds::Node::Create({o.domain_id, "plugtherm-dash", o.profile, o.security, dds::kDashIdentity, {}, {}, command_deadline_ms, o.link});
}

Result<OpenedTap> OpenTap(const CommonOptions& o, const std::string& name, const std::string& zone) {
  if (!zone.empty())
    if (Status s = ValidateZoneId(zone); !s.ok()) return Status::InvalidArgument("--zone: " + s.message());
  auto topic = FindTopic(name);
  if (!topic.ok()) return topic.status();
  auto node = OpenNode(o);
  if (!node.ok()) return node.status();
  auto tap = TopicTap::Open(**node, *topic, zone);
  if (!tap.ok()) return tap.status();
  OpenedTap opened;
  opened.node = std::move(node).value();
  opened.tap = std::move(tap).value();
  opened.dds_topic = topic->dds_topic;
  return opened;
}

int Fail(const Status& s) {
  PrintErr("plugtherm-dash: {}\n", s.ToString());
  return 2;
}

}  // namespace plugtherm::dash

int main(int argc, char** argv) {
  using namespace plugtherm::dash;
  auto common = std::make_shared<CommonOptions>();
  common->domain_id = plugtherm::dds::DomainFromEnvironment(0);
  CLI::App app{"plugtherm-dash: the live plugtherm system (list, echo, hz, watch) and Transitions Books (book)"};
  app.set_version_flag("--version", "plugtherm-dash " PLUGTHERM_VERSION);
  app.require_subcommand(1);
  app.add_option("--domain", common->domain_id, "DDS domain id (default: PLUGTHERM_DOMAIN_ID or 0)")->check(plugtherm::dds::kDomainIdFlag);
  app.add_option("--profile", common->profile, "Fast DDS XML profile (default: FASTRTPS_DEFAULT_PROFILES_FILE or loopback)");
  app.add_option("--link", common->link, "DDS timing preset: loopback, lan or wifi (default: lan with a profile, else loopback)");
  app.add_option("--security", common->security, "DDS-Security folder, identity dash (deploy/security/make-pki.sh)");
  RegisterList(app, common);
  RegisterEcho(app, common);
  RegisterHz(app, common);
  RegisterWatch(app, common);
  RegisterBook(app);
  return plugtherm::RunWithCheckedOutput("plugtherm-dash", [&] {
    CLI11_PARSE(app, argc, argv);
    return 0;
  });
}
