// SPDX-License-Identifier: Apache-2.0
// Mean-feature ranking and the buffer rebuild (see curation.hpp for the rule).
#include "streak/learn/curation.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <numeric>

#include "streak/core/check.hpp"
#include "streak/model/edges.hpp"

namespace streak::learn {
namespace {

// f(s) of one sample under model, written to column `col` of features (54 x n).
void write_feature(model::Gtm<float>& model, const scene::Sample& sample, Eigen::MatrixXf& edges,
                   Eigen::MatrixXf& features, Eigen::Index col) {
  model::one_hot_edges(sample.before, edges);
  features.col(col) = model.forward(edges, sample.time_min).features;
}

// The kept candidates of one session (select_samples), with rank and weight.
std::vector<MemorySample> keep_selected(const BufferConfig& config, std::uint64_t seed,
                                        std::int32_t rebuild_session, std::int32_t source_session,
                                        const Eigen::MatrixXf& features,
                                        std::span<const scene::Sample* const> samples,
                                        std::int64_t quota, double weight,
                                        const std::function<MemorySample(std::int32_t)>& copy) {
  SelectionInput input;
  input.features = &features;
  input.samples = samples;
  input.quota = quota;
  input.seed = selection_seed(seed, rebuild_session, source_session);
  const std::vector<std::int32_t> chosen = select_samples(config.selection, input);
  std::vector<MemorySample> kept;
  kept.reserve(chosen.size());
  for (std::size_t r = 0; r < chosen.size(); ++r) {
    MemorySample sample = copy(chosen[r]);
    sample.rank = static_cast<std::int32_t>(r);
    sample.weight = weight;
    kept.push_back(std::move(sample));
  }
  return kept;
}

}  // namespace

Eigen::MatrixXf sample_features(model::Gtm<float>& model, std::span<const SessionSample> samples) {
  Eigen::MatrixXf features(model::kFeatureLength, static_cast<Eigen::Index>(samples.size()));
  Eigen::MatrixXf edges;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    STREAK_CHECK(samples[s].sample != nullptr, "sample_features: null sample");
    write_feature(model, *samples[s].sample, edges, features, static_cast<Eigen::Index>(s));
  }
  return features;
}

Eigen::MatrixXf sample_features(model::Gtm<float>& model, std::span<const MemorySample> samples) {
  Eigen::MatrixXf features(model::kFeatureLength, static_cast<Eigen::Index>(samples.size()));
  Eigen::MatrixXf edges;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    write_feature(model, samples[s].sample, edges, features, static_cast<Eigen::Index>(s));
  }
  return features;
}

BufferCurator::BufferCurator(MemoryStore& store, BufferConfig config, std::uint64_t seed)
    : store_(store), config_(config), seed_(seed) {
  STREAK_CHECK(validate_buffer_config(config_).ok(), "BufferCurator: invalid buffer config");
}

Result<CurationReport> BufferCurator::rebuild(model::Gtm<float>& model, std::int32_t session,
                                              std::span<const SessionSample> new_samples) {
  const FeatureSource from_model =
      [&model](std::span<const SampleKey>,
               std::span<const scene::Sample* const> samples) -> Result<Eigen::MatrixXf> {
    Eigen::MatrixXf features(model::kFeatureLength, static_cast<Eigen::Index>(samples.size()));
    Eigen::MatrixXf edges;
    for (std::size_t s = 0; s < samples.size(); ++s) {
      write_feature(model, *samples[s], edges, features, static_cast<Eigen::Index>(s));
    }
    return features;
  };
  return rebuild(from_model, session, new_samples);
}

Result<CurationReport> BufferCurator::rebuild(const FeatureSource& features_of,
                                              std::int32_t session,
                                              std::span<const SessionSample> new_samples) {
  STREAK_CHECK(!new_samples.empty(), "rebuild: the new session has no samples");
  const auto start = std::chrono::steady_clock::now();
  auto held = store_.list_sessions();
  if (!held) return held.error();
  CurationReport report;

  // Older sessions first: re-rank what the store kept with the current model, keep the new quota.
  for (const MemorySession& info : *held) {
    if (info.session >= session) {
      return make_error(ErrorCode::kState,
                        "buffer rebuild after session {}: the store already holds session {}",
                        session, info.session);
    }
    auto candidates = store_.load_session(info.session);
    if (!candidates) return candidates.error();
    std::vector<SampleKey> keys;
    std::vector<const scene::Sample*> samples;
    for (const MemorySample& candidate : *candidates) {
      keys.push_back(candidate.key);
      samples.push_back(&candidate.sample);
    }
    auto features = features_of(keys, samples);
    if (!features) return features.error();
    const std::int32_t age = session - info.session + 1;
    std::vector<MemorySample> kept =
        keep_selected(config_, seed_, session, info.session, *features, samples,
                      buffer_quota(config_, info.n_source, age), buffer_weight(config_, age),
                      [&](std::int32_t c) { return (*candidates)[static_cast<std::size_t>(c)]; });
    report.sessions.push_back(CurationSessionReport{info.session, info.n_source,
                                                    static_cast<std::int64_t>(candidates->size()),
                                                    static_cast<std::int64_t>(kept.size())});
    report.n_kept += static_cast<std::int64_t>(kept.size());
    if (Status status = store_.replace_session(info, std::move(kept)); !status) {
      return status.error();
    }
  }

  // The newest session: all of D_k are candidates, age 1.
  std::vector<SampleKey> keys;
  std::vector<const scene::Sample*> samples;
  for (const SessionSample& item : new_samples) {
    keys.push_back(item.key);
    samples.push_back(item.sample);
  }
  auto features = features_of(keys, samples);
  if (!features) return features.error();
  const MemorySession info{session, static_cast<std::int64_t>(new_samples.size())};
  std::vector<MemorySample> kept = keep_selected(
      config_, seed_, session, session, *features, samples, buffer_quota(config_, info.n_source, 1),
      buffer_weight(config_, 1), [&](std::int32_t c) {
        const SessionSample& item = new_samples[static_cast<std::size_t>(c)];
        STREAK_CHECK(item.key.session == session, "rebuild: a sample of another session");
        return MemorySample{item.key, 0.0, 0, *item.sample};
      });
  report.sessions.push_back(CurationSessionReport{info.session, info.n_source, info.n_source,
                                                  static_cast<std::int64_t>(kept.size())});
  report.n_kept += static_cast<std::int64_t>(kept.size());
  if (Status status = store_.replace_session(info, std::move(kept)); !status) {
    return status.error();
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace streak::learn
