// SPDX-License-Identifier: Apache-2.0
// The graph service's checkpoint log in JSON (see graph_checkpoint.hpp).
#include "graph_checkpoint.hpp"

#include "streak/core/state_file.hpp"

namespace streak::services {
namespace {

constexpr const char* kFormat = "streak-graph-state";
constexpr int kVersion = 1;

nlohmann::json to_json(const GraphCheckpoint& c) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [household, n] : c.counts) {
    counts[household] = {{"session", n.session},
                         {"n_train_days", n.n_train_days},
                         {"n_test_days", n.n_test_days},
                         {"n_train_samples", n.n_train_samples},
                         {"n_test_samples", n.n_test_samples},
                         {"n_ticks", n.n_ticks}};
  }
  return {{"next_seq", c.next_seq},
          {"sample_seq", c.sample_seq},
          {"state_seq", c.state_seq},
          {"household", c.household},
          {"session", c.session},
          {"home", c.home},
          {"split", c.split == scene::Split::kTrain ? 0 : 1},
          {"day", c.day},
          {"n_sessions_ended", c.n_sessions_ended},
          {"counts", counts}};
}

GraphCheckpoint from_json(const nlohmann::json& j) {  // throws on a missing or mistyped field
  GraphCheckpoint c;
  c.next_seq = j.at("next_seq").get<std::uint64_t>();
  c.sample_seq = j.at("sample_seq").get<std::uint64_t>();
  c.state_seq = j.at("state_seq").get<std::uint64_t>();
  c.household = j.at("household").get<std::string>();
  c.session = j.at("session").get<std::int32_t>();
  c.home = j.at("home").get<scene::ParentVector>();
  c.split = j.at("split").get<int>() == 0 ? scene::Split::kTrain : scene::Split::kTest;
  c.day = j.at("day").get<std::int32_t>();
  c.n_sessions_ended = j.at("n_sessions_ended").get<int>();
  for (const auto& [household, n] : j.at("counts").items()) {
    c.counts[household] = {
        n.at("session").get<std::int32_t>(),         n.at("n_train_days").get<std::uint32_t>(),
        n.at("n_test_days").get<std::uint32_t>(),    n.at("n_train_samples").get<std::uint64_t>(),
        n.at("n_test_samples").get<std::uint64_t>(), n.at("n_ticks").get<std::uint64_t>()};
  }
  return c;
}

}  // namespace

Result<CheckpointLog> CheckpointLog::load(const std::filesystem::path& path) {
  CheckpointLog log(path);
  if (path.empty()) return log;
  auto doc = load_state_file(path, kFormat, kVersion);
  if (!doc) return doc.error();
  if (!*doc) return log;
  try {
    // A restart continues from the oldest; the newer ones are regenerated and taken again.
    log.kept_ = {from_json((**doc).at("checkpoints").at(0))};
  } catch (const nlohmann::json::exception& e) {
    return make_error(ErrorCode::kParse, "{}: bad checkpoint: {}", path.string(), e.what());
  }
  return log;
}

bool CheckpointLog::drop_done(const ConsumerMarks& done) {
  std::size_t newest_done = 0;
  for (std::size_t i = 0; i < kept_.size(); ++i) {
    if (kept_[i].sample_seq < done.samples_next_seq && kept_[i].state_seq < done.states_next_seq) {
      newest_done = i;
    }
  }
  kept_.erase(kept_.begin(), kept_.begin() + static_cast<std::ptrdiff_t>(newest_done));
  return newest_done > 0;
}

Status CheckpointLog::append(GraphCheckpoint checkpoint, const ConsumerMarks& done) {
  kept_.push_back(std::move(checkpoint));
  drop_done(done);
  return save();
}

Result<bool> CheckpointLog::prune(const ConsumerMarks& done) {
  if (!drop_done(done)) return false;
  if (auto saved = save(); !saved) return saved.error();
  return true;
}

Status CheckpointLog::save() const {
  if (path_.empty()) return ok_status();
  nlohmann::json list = nlohmann::json::array();
  for (const GraphCheckpoint& checkpoint : kept_) list.push_back(to_json(checkpoint));
  return save_state_file(path_, kFormat, kVersion, {{"checkpoints", list}});
}

}  // namespace streak::services
