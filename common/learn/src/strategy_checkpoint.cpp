// SPDX-License-Identifier: Apache-2.0
// A strategy's per-session checkpoint: the model file plus a JSON sibling with the session and
// the memory listing (see strategy_checkpoint.hpp).
#include "streak/learn/strategy_checkpoint.hpp"

#include <fstream>

#include "streak/core/atomic_file.hpp"

namespace streak::learn {
namespace {

constexpr const char* kFormat = "streak-strategy-checkpoint";

std::filesystem::path with_suffix(const std::filesystem::path& base, const char* suffix) {
  std::filesystem::path path = base;
  path += suffix;
  return path;
}

}  // namespace

std::filesystem::path checkpoint_model_path(const std::filesystem::path& base) {
  return with_suffix(base, ".ckpt");
}

std::filesystem::path checkpoint_json_path(const std::filesystem::path& base) {
  return with_suffix(base, ".json");
}

Status save_strategy_checkpoint(const std::filesystem::path& base,
                                const StrategyCheckpoint& checkpoint) {
  const std::filesystem::path model_path = checkpoint_model_path(base);
  if (Status status = model::save_checkpoint(model_path, checkpoint.model); !status) return status;

  nlohmann::json sessions = nlohmann::json::array();
  for (const MemorySession& info : checkpoint.memory_sessions) {
    sessions.push_back({{"session", info.session}, {"n_source", info.n_source}});
  }
  nlohmann::json samples = nlohmann::json::array();
  for (const MemoryRecord& record : checkpoint.memory) {
    samples.push_back({{"session", record.key.session},
                       {"day", record.key.day},
                       {"index", record.key.index},
                       {"weight", record.weight},
                       {"rank", record.rank}});
  }
  const nlohmann::json doc{{"format", kFormat},
                           {"version", kStrategyCheckpointVersion},
                           {"strategy", checkpoint.strategy},
                           {"session", checkpoint.session},
                           {"model_file", model_path.filename().string()},
                           {"metadata", checkpoint.metadata},
                           {"memory", {{"sessions", sessions}, {"samples", samples}}}};
  return write_file_atomically(checkpoint_json_path(base), doc.dump(1));
}

Result<StrategyCheckpoint> load_strategy_checkpoint(const std::filesystem::path& base) {
  const std::filesystem::path json_path = checkpoint_json_path(base);
  std::ifstream in(json_path, std::ios::binary);
  if (!in) return make_error(ErrorCode::kIo, "{}: cannot open", json_path.string());
  nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    return make_error(ErrorCode::kParse, "{}: not a JSON object", json_path.string());
  }
  if (doc.value("format", "") != kFormat) {
    return make_error(ErrorCode::kParse, "{}: format is not '{}'", json_path.string(), kFormat);
  }
  if (doc.value("version", -1) != kStrategyCheckpointVersion) {
    return make_error(ErrorCode::kParse, "{}: unsupported version (this build reads {})",
                      json_path.string(), kStrategyCheckpointVersion);
  }
  StrategyCheckpoint checkpoint;
  try {
    checkpoint.strategy = doc.at("strategy").get<std::string>();
    checkpoint.session = doc.at("session").get<std::int32_t>();
    checkpoint.metadata = doc.value("metadata", nlohmann::json::object());
    for (const auto& s : doc.at("memory").at("sessions")) {
      checkpoint.memory_sessions.push_back(
          MemorySession{s.at("session").get<std::int32_t>(), s.at("n_source").get<std::int64_t>()});
    }
    for (const auto& s : doc.at("memory").at("samples")) {
      checkpoint.memory.push_back(MemoryRecord{
          SampleKey{s.at("session").get<std::int32_t>(), s.at("day").get<std::int32_t>(),
                    s.at("index").get<std::int32_t>()},
          s.at("weight").get<double>(), s.at("rank").get<std::int32_t>()});
    }
  } catch (const nlohmann::json::exception& e) {
    return make_error(ErrorCode::kParse, "{}: {}", json_path.string(), e.what());
  }
  auto model = model::load_checkpoint(checkpoint_model_path(base));
  if (!model) return model.error();
  checkpoint.model = std::move(*model);
  return checkpoint;
}

}  // namespace streak::learn
