// SPDX-License-Identifier: Apache-2.0
// Scene <-> IDL conversions with their validation.
#include "streak/dds/wire.hpp"

#include "streak/scene/limits.hpp"

namespace streak::dds {

msg::Split to_msg(scene::Split split) {
  return split == scene::Split::kTrain ? msg::SPLIT_TRAIN : msg::SPLIT_TEST;
}

scene::Split from_msg(msg::Split split) {
  return split == msg::SPLIT_TRAIN ? scene::Split::kTrain : scene::Split::kTest;
}

std::uint8_t split_octet(scene::Split split) { return split == scene::Split::kTrain ? 0 : 1; }

msg::Relation to_msg(scene::Relation relation) {
  return relation == scene::Relation::kInside ? msg::RELATION_INSIDE : msg::RELATION_ON;
}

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

namespace {

Status check_household_name(const std::string& household) {
  if (household.empty() || household.size() > scene::kMaxNameLength) {
    return make_error(ErrorCode::kValidation, "household name of {} characters, expected 1..{}",
                      household.size(), scene::kMaxNameLength);
  }
  return ok_status();
}

Result<scene::Relation> relation_of(msg::Relation relation) {
  switch (relation) {
    case msg::RELATION_INSIDE: return scene::Relation::kInside;
    case msg::RELATION_ON: return scene::Relation::kOn;
  }
  return make_error(ErrorCode::kValidation, "unknown relation value {}",
                    static_cast<int>(relation));
}

// The fields every message of a household's day carries (an observation has no session).
Status check_day_place(const std::string& household, std::uint32_t split, std::int32_t day) {
  if (Status name = check_household_name(household); !name) return name;
  if (split > 1) {
    return make_error(ErrorCode::kValidation, "split {} is neither 0 (train) nor 1 (test)", split);
  }
  if (day < 0 || day >= scene::kMaxDays) {
    return make_error(ErrorCode::kValidation, "day {} outside [0, {})", day, scene::kMaxDays);
  }
  return ok_status();
}

// The fields a sample and a session event share.
Status check_place(const std::string& household, std::int32_t session, std::uint8_t split,
                   std::int32_t day) {
  if (Status place = check_day_place(household, split, day); !place) return place;
  if (session < 0 || session >= scene::kMaxSessions) {
    return make_error(ErrorCode::kValidation, "session {} outside [0, {})", session,
                      scene::kMaxSessions);
  }
  return ok_status();
}

}  // namespace

Result<scene::Observation> from_msg(const msg::Observation& message) {
  // The graph service places a row by its household, split, day and time: none of them may be
  // out of range.
  if (Status place = check_day_place(message.household(), message.split(), message.day()); !place) {
    return place.error();
  }
  if (!scene::is_day_time(message.time_min())) {
    return make_error(ErrorCode::kValidation, "time {} outside a day's [0, {}] minutes",
                      message.time_min(), scene::kMaxDayMinutes);
  }
  scene::Observation row;
  row.time_min = message.time_min();
  row.object_id = message.object_id();
  row.location_id = message.location_id();
  auto relation = relation_of(message.relation());
  if (!relation) return relation.error();
  row.relation = *relation;
  return row;
}

Result<scene::RobotReport> from_msg(const msg::RobotObservation& message) {
  if (Status name = check_household_name(message.household()); !name) return name.error();
  auto relation = relation_of(message.relation());
  if (!relation) return relation.error();
  return scene::RobotReport{message.household(), message.stamp_s(), message.object_id(), *relation,
                            message.location_id()};
}

Status check_session_event(const msg::SessionEvent& event) {
  if (Status place = check_place(event.household(), event.session(), event.split(), event.day());
      !place) {
    return place;
  }
  if (event.kind() > msg::TIME_ADVANCE) {
    return make_error(ErrorCode::kValidation, "unknown event kind {}",
                      static_cast<int>(event.kind()));
  }
  for (const std::uint32_t days : {event.n_train_days(), event.n_test_days()}) {
    if (days > static_cast<std::uint32_t>(scene::kMaxDays)) {
      return make_error(ErrorCode::kValidation, "{} days in a split, above {}", days,
                        scene::kMaxDays);
    }
  }
  if (event.kind() == msg::DAY_BEGIN && !scene::is_day_time(event.first_time_min())) {
    return make_error(ErrorCode::kValidation, "first time {} outside a day's [0, {}] minutes",
                      event.first_time_min(), scene::kMaxDayMinutes);
  }
  if ((event.kind() == msg::DAY_END || event.kind() == msg::TIME_ADVANCE) &&
      !scene::is_day_time(event.last_time_min())) {
    return make_error(ErrorCode::kValidation, "last time {} outside a day's [0, {}] minutes",
                      event.last_time_min(), scene::kMaxDayMinutes);
  }
  return ok_status();
}

Result<scene::Sample> from_msg(const msg::TrainingSample& message, std::size_t n_nodes) {
  if (Status place =
          check_place(message.household(), message.session(), message.split(), message.day());
      !place) {
    return place.error();
  }
  if (message.index_in_day() >= static_cast<std::uint32_t>(scene::kMaxSamplesPerDay)) {
    return make_error(ErrorCode::kValidation, "sample index {} outside [0, {})",
                      message.index_in_day(), scene::kMaxSamplesPerDay);
  }
  if (!scene::is_day_time(message.time_min())) {
    return make_error(ErrorCode::kValidation, "time {} outside a day's [0, {}] minutes",
                      message.time_min(), scene::kMaxDayMinutes);
  }
  auto before = from_wire(message.before(), n_nodes);
  if (!before) return make_error(ErrorCode::kValidation, "before: {}", before.error().message);
  auto after = from_wire(message.after(), n_nodes);
  if (!after) return make_error(ErrorCode::kValidation, "after: {}", after.error().message);
  return scene::Sample{message.time_min(), std::move(*before), std::move(*after)};
}

}  // namespace streak::dds
