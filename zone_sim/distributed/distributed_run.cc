#include "zone_sim/distributed/distributed_run.h"

#include <chrono>

#include "zone_sim/distributed/remote_zone_controller.h"

namespace plugtherm::sim::distributed {
namespace {

class RemoteHost final : public experiment::ControllerHost {
 public:
  explicit RemoteHost(CosimLink& link) : link_(link) {}
  Result<std::unique_ptr<controllers::ZoneController>> Make(const experiment::ZoneSetup& z) override {
    return std::unique_ptr<controllers::ZoneController>(std::make_unique<RemoteZoneController>(link_, z.zone_id));
  }
  Status status() const override { return link_.status(); }
  // A child given up while the trainer's book caught up: the run did not finish as it should.
  Status Finish() override {
    link_.Drain();
    return link_.status();
  }

 private:
  CosimLink& link_;
};

}  // namespace

Result<experiment::RunResult> RunDistributedSeason(const experiment::RunOptions& o, const CosimOptions& cosim) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto zones = experiment::PlanZones(o);
  if (!zones.ok()) return zones.status();
  if (o.controller.kind != controllers::ControllerSpec::Kind::kNfq)
    return Status::InvalidArgument("run: --distributed runs the learning controller (nfq) only");
  std::vector<AgentLaunch> launches;
  for (const experiment::ZoneSetup& z : *zones) launches.push_back({z.zone_id, z.config});
  auto link = CosimLink::Start(cosim, launches);
  if (!link.ok()) return link.status();
  RemoteHost host(**link);
  experiment::RunOptions one_thread = o;  // the link serves one thread; the agents are the parallel part
  one_thread.threads = 1;
  auto r = experiment::RunSeason(one_thread, &host);
  if (!r.ok()) return r.status();
  r->distributed = true;
  r->setpoint_misses = (*link)->misses();
  r->restarts = (*link)->restarts();
  r->wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace plugtherm::sim::distributed
