// SPDX-License-Identifier: Apache-2.0
// EWC consolidation: the empirical Fisher, the penalty and its gradient (see consolidation.hpp).
#include "streak/learn/consolidation.hpp"

#include <cmath>
#include <utility>

#include "streak/core/check.hpp"
#include "streak/core/enum_names.hpp"
#include "streak/model/edges.hpp"

namespace streak::learn {

const char* fisher_mode_name(FisherMode mode) {
  switch (mode) {
    case FisherMode::kReplace: return "replace";
    case FisherMode::kOnline: return "online";
    case FisherMode::kPerSession: return "per-session";
  }
  return "?";
}

Result<FisherMode> parse_fisher_mode(std::string_view text) {
  return parse_enum(text,
                    std::array{FisherMode::kReplace, FisherMode::kOnline, FisherMode::kPerSession},
                    fisher_mode_name, "Fisher mode");
}

const char* fisher_data_name(FisherData data) {
  switch (data) {
    case FisherData::kTrainingSet: return "training-set";
    case FisherData::kNewSamples: return "new";
  }
  return "?";
}

Result<FisherData> parse_fisher_data(std::string_view text) {
  return parse_enum(text, std::array{FisherData::kTrainingSet, FisherData::kNewSamples},
                    fisher_data_name, "Fisher data");
}

const char* fisher_scale_name(FisherScale scale) {
  switch (scale) {
    case FisherScale::kRaw: return "raw";
    case FisherScale::kMeanOne: return "mean-one";
  }
  return "?";
}

Result<FisherScale> parse_fisher_scale(std::string_view text) {
  return parse_enum(text, std::array{FisherScale::kRaw, FisherScale::kMeanOne}, fisher_scale_name,
                    "Fisher scale");
}

Status validate_consolidation_config(const ConsolidationConfig& config) {
  if (!std::isfinite(config.lambda) || config.lambda < 0.0) {
    return make_error(ErrorCode::kConfig, "lambda must be finite and >= 0, got {}", config.lambda);
  }
  if (!(config.gamma >= 0.0 && config.gamma <= 1.0)) {
    return make_error(ErrorCode::kConfig, "gamma must be in [0, 1], got {}", config.gamma);
  }
  return ok_status();
}

Eigen::VectorXf compute_fisher(model::Gtm<float>& model, std::span<const SessionSample> samples) {
  STREAK_CHECK(!samples.empty(), "compute_fisher: no samples");
  const Eigen::Index n_params = model.n_params();
  Eigen::VectorXd sum_sq = Eigen::VectorXd::Zero(n_params);
  Eigen::VectorXf grad(n_params);
  Eigen::MatrixXf edges;
  for (const SessionSample& item : samples) {
    STREAK_CHECK(item.sample != nullptr, "compute_fisher: null sample");
    model::one_hot_edges(item.sample->before, edges);
    model.loss_and_gradient(edges, item.sample->after, item.sample->time_min, grad);
    sum_sq.array() += grad.cast<double>().array().square();
  }
  return (sum_sq / static_cast<double>(samples.size())).cast<float>();
}

Consolidation::Consolidation(ConsolidationConfig config) : config_(config) {}

void Consolidation::consolidate(const Eigen::VectorXf& fisher_computed,
                                const Eigen::VectorXf& params) {
  STREAK_CHECK(fisher_computed.size() == params.size() && params.size() > 0,
               "consolidate: the Fisher and the parameters must both have n_params entries");
  Eigen::VectorXf fisher_new = fisher_computed;
  if (config_.fisher_scale == FisherScale::kMeanOne) {
    const double mean = fisher_computed.cast<double>().mean();
    // A zero Fisher (no gradient anywhere) stays zero: nothing is important.
    if (mean > 0.0) fisher_new = (fisher_computed.cast<double>() / mean).cast<float>();
  }
  if (fisher_.size() != fisher_new.size() || config_.fisher_mode == FisherMode::kReplace) {
    fisher_ = fisher_new;
    anchor_ = params;
  } else if (config_.fisher_mode == FisherMode::kOnline) {
    fisher_ = static_cast<float>(config_.gamma) * fisher_ + fisher_new;
    anchor_ = params;
  } else {
    // sum_j F_j (theta - a_j)^2 = F (theta - a)^2 + const with F = sum_j F_j,
    // a = sum_j F_j a_j / F; in double, rounded to float once.
    const Eigen::ArrayXd f_old = fisher_.cast<double>().array();
    const Eigen::ArrayXd f_new = fisher_new.cast<double>().array();
    const Eigen::ArrayXd f_sum = f_old + f_new;
    const Eigen::ArrayXd weighted =
        f_old * anchor_.cast<double>().array() + f_new * params.cast<double>().array();
    anchor_ = (f_sum > 0.0).select(weighted / f_sum, params.cast<double>().array()).cast<float>();
    fisher_ = f_sum.cast<float>();
  }
}

void Consolidation::restore(Eigen::VectorXf fisher, Eigen::VectorXf anchor) {
  STREAK_CHECK(fisher.size() == anchor.size(), "restore: Fisher and anchor sizes differ");
  fisher_ = std::move(fisher);
  anchor_ = std::move(anchor);
}

double Consolidation::penalty(const Eigen::VectorXf& params) const {
  if (!active()) return 0.0;
  STREAK_CHECK(params.size() == anchor_.size(), "penalty: params must have n_params entries");
  const Eigen::ArrayXd diff = params.cast<double>().array() - anchor_.cast<double>().array();
  return 0.5 * config_.lambda * (fisher_.cast<double>().array() * diff.square()).sum();
}

void Consolidation::add_gradient(const Eigen::VectorXf& params, Eigen::VectorXf& grad) const {
  if (!active()) return;
  STREAK_CHECK(params.size() == anchor_.size() && grad.size() == anchor_.size(),
               "add_gradient: params and grad must have n_params entries");
  const auto lambda = static_cast<float>(config_.lambda);
  grad.array() += lambda * fisher_.array() * (params.array() - anchor_.array());
}

}  // namespace streak::learn
