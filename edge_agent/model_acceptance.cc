#include "edge_agent/model_acceptance.h"

#include <fmt/format.h>

#include "core/dds/conversions.h"
#include "core/learning/q_model_codec.h"

namespace plugtherm::edge {

Result<learning::QModel> AcceptModelUpdate(const msg::ModelUpdate& update, const control::RetrainRequest& request,
                                           const learning::MlpShape& expected) {
  if (Status s = dds::CheckReceived(update); !s.ok()) return s;
  if (update.zone_id() != request.zone_id)
    return Status::InvalidArgument(fmt::format("model update for zone '{}', not '{}'", update.zone_id(), request.zone_id));
  if (update.request_id() != request.request_id)
    return Status::InvalidArgument(fmt::format("model update version {} answers request {}, not this agent's open request {}",
                                               update.version(), update.request_id(), request.request_id));
  if (update.version() != request.base_version + 1)
    return Status::InvalidArgument(fmt::format("model update version {}: the answer to request {} is version {}", update.version(),
                                               request.request_id, request.base_version + 1));
  if (update.trained_up_to_seq() != request.up_to_seq)
    return Status::InvalidArgument(fmt::format("model update version {} trained up to transition {}, request {} named {}",
                                               update.version(), update.trained_up_to_seq(), request.request_id, request.up_to_seq));
  auto model = learning::DecodeQModel(update.model(), expected);
  if (!model.ok()) return Status::Corruption(fmt::format("model update version {}: {}", update.version(), model.status().message()));
  return model;
}

}  // namespace plugtherm::edge
