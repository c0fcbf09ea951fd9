// SPDX-License-Identifier: Apache-2.0
// Scene <-> IDL conversions with their validation.
#include "streak/dds/wire.hpp"

namespace streak::dds {

msg::Split to_msg(scene::Split split) {
  return split == scene::Split::kTrain ? msg::SPLIT_TRAIN : msg::SPLIT_TEST;
}

scene::Split from_msg(msg::Split split) {
  return split == msg::SPLIT_TRAIN ? scene::Split::kTrain : scene::Split::kTest;
}

std::uint8_t split_octet(scene::Split split) { return split == scene::Split::kTrain ? 0 : 1; }

std::vector<std::int16_t> to_wire(const scene::ParentVector& parent) {
  return std::vector<std::int16_t>(parent.begin(), parent.end());
}

Result<scene::ParentVector> from_wire(const std::vector<std::int16_t>& parent, std::size_t n) {
  if (parent.size() != n) {
    return make_error(ErrorCode::kValidation, "parent vector has {} entries, expected {}",
                      parent.size(), n);
  }
  scene::ParentVector out(parent.size());
  for (std::size_t i = 0; i < parent.size(); ++i) {
    if (parent[i] < -1 || parent[i] >= static_cast<std::int32_t>(n)) {
      return make_error(ErrorCode::kValidation, "node {} has parent index {} outside [-1, {})", i,
                        parent[i], n);
    }
    out[i] = parent[i];
  }
  return out;
}

Result<scene::Observation> from_msg(const msg::Observation& message) {
  scene::Observation row;
  row.time_min = message.time_min();
  row.object_id = message.object_id();
  row.location_id = message.location_id();
  switch (message.relation()) {
    case msg::RELATION_INSIDE: row.relation = scene::Relation::kInside; break;
    case msg::RELATION_ON: row.relation = scene::Relation::kOn; break;
    default:
      return make_error(ErrorCode::kValidation, "unknown relation value {}",
                        static_cast<int>(message.relation()));
  }
  return row;
}

Result<scene::Sample> from_msg(const msg::TrainingSample& message, std::size_t n_nodes) {
  auto before = from_wire(message.before(), n_nodes);
  if (!before) return make_error(ErrorCode::kValidation, "before: {}", before.error().message);
  auto after = from_wire(message.after(), n_nodes);
  if (!after) return make_error(ErrorCode::kValidation, "after: {}", after.error().message);
  return scene::Sample{message.time_min(), std::move(*before), std::move(*after)};
}

}  // namespace streak::dds
