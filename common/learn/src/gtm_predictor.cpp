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

namespace {

class OwnedGtmPredictor final : public eval::RelocationPredictor {
 public:
  OwnedGtmPredictor(const model::Gtm<float>& model, std::string name)
      : model_(model.mask(), model.params()), predictor_(model_, std::move(name)) {}

  std::string name() const override { return predictor_.name(); }
  Eigen::MatrixXf step(const Eigen::MatrixXf& edges, double time_min) override {
    return predictor_.step(edges, time_min);
  }

 private:
  model::Gtm<float> model_;
  GtmPredictor predictor_;
};

}  // namespace

std::unique_ptr<eval::RelocationPredictor> gtm_predictor_copy(const model::Gtm<float>& model,
                                                              std::string name) {
  return std::make_unique<OwnedGtmPredictor>(model, std::move(name));
}

}  // namespace streak::learn
