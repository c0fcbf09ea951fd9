// SPDX-License-Identifier: Apache-2.0
// Memory-buffer curation (paper eq. 6-7, algorithm.md section 4): which samples of each past
// session are "most informative", i.e. closest to the mean embedded feature of their session.
//
// Feature of a sample: f(s) = GtmOutput::features of the model's forward pass on the one-hot
// edges of s.before at s.time_min, 54 values = [ mean over nodes of (out_i + in_i) / 2 (h) ;
// mean of x_ij over the edges of G_t (h) ; c(t) (14) ] (see gtm.hpp). This is our reading of
// eq. 6's "node, edge and time-encoding embeddings": the three parts are concatenated, not summed,
// because they have different meanings. Which candidates are kept is BufferConfig::selection
// (selection.hpp); the paper's rule ranks by ||f(s) - c_l||, c_l the mean of f over the session's
// candidates.
//
// Rebuild after session k, with the CURRENT model (theta^k), for every session j <= k:
//   candidates(k) = all of D_k (given); candidates(j < k) = the samples the store kept for j at
//   the previous rebuild (a robot's memory holds nothing else: "adjusting the number of samples
//   in the previous memory based on their informativeness", paper section III-C);
//   the selection rule is applied again to the candidates' features under theta^k;
//   keep min(buffer_quota(|D_j|, k - j + 1), |candidates|) of them, each with its rank and
//   buffer_weight, and store them (in stream order).
// So a session's kept set shrinks as it ages and is re-ranked every time.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "streak/core/result.hpp"
#include "streak/learn/buffer_quota.hpp"
#include "streak/learn/memory_store.hpp"
#include "streak/learn/seed.hpp"
#include "streak/learn/selection.hpp"
#include "streak/learn/session_sample.hpp"
#include "streak/model/gtm.hpp"

namespace streak::learn {

// Features of samples under model: kFeatureLength (54) x n, column s = f(samples[s]).
Eigen::MatrixXf sample_features(model::Gtm<float>& model, std::span<const SessionSample> samples);
// Same for stored samples.
Eigen::MatrixXf sample_features(model::Gtm<float>& model, std::span<const MemorySample> samples);

struct CurationSessionReport {
  std::int32_t session = 0;
  std::int64_t n_source = 0;      // |D_j|
  std::int64_t n_candidates = 0;  // what it was chosen from
  std::int64_t n_kept = 0;        // what the store holds now
};

struct CurationReport {
  std::vector<CurationSessionReport> sessions;  // ascending by session
  std::int64_t n_kept = 0;                      // |M_k|
  double seconds = 0.0;                         // wall time of the rebuild
};

class BufferCurator {
 public:
  // store must outlive the curator. config must be valid (validate_buffer_config). seed: the
  // run's seed (SelectionRule::kRandom draws from it).
  BufferCurator(MemoryStore& store, BufferConfig config, std::uint64_t seed = kDefaultSeed);

  const BufferConfig& config() const { return config_; }

  // The rebuild after session k (see the file comment). new_samples = D_k (every key.session ==
  // session), stream order, not empty; every session already in the store must be < session.
  // Errors: the store's, or kState if the store holds a session >= session.
  Result<CurationReport> rebuild(model::Gtm<float>& model, std::int32_t session,
                                 std::span<const SessionSample> new_samples);
  // The same rebuild with the candidates' features from elsewhere (the buffer service gets them
  // from the trainer, computed under theta^k by the same forward pass): features_of(keys,
  // samples) returns kFeatureLength x n, column c the feature of keys[c].
  using FeatureSource = std::function<Result<Eigen::MatrixXf>(
      std::span<const SampleKey> keys, std::span<const scene::Sample* const> samples)>;
  Result<CurationReport> rebuild(const FeatureSource& features_of, std::int32_t session,
                                 std::span<const SessionSample> new_samples);

 private:
  MemoryStore& store_;
  BufferConfig config_;
  std::uint64_t seed_;
};

}  // namespace streak::learn
