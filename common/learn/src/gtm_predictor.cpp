// SPDX-License-Identifier: Apache-2.0
// The GTM as an eval::RelocationPredictor (see gtm_predictor.hpp).
#include "streak/learn/gtm_predictor.hpp"

#include <utility>

#include "streak/core/check.hpp"

namespace streak::learn {

GtmPredictor::GtmPredictor(model::Gtm<float>& model, std::string name)
    : model_(model), name_(std::move(name)) {}

Eigen::MatrixXf GtmPredictor::step(const Eigen::MatrixXf& edges, double time_min) {
  STREAK_CHECK(edges.rows() == model_.n_nodes() && edges.cols() == model_.n_nodes(),
               "GtmPredictor::step: edges must be N x N");
  return model_.forward(edges, time_min).probabilities;
}

}  // namespace streak::learn
