// SPDX-License-Identifier: Apache-2.0
// The GTM behind the evaluation's RelocationPredictor interface, so the learned model is scored by
// exactly the rollout code that scores the baselines (algorithm.md section 5). The model's own
// output already has the interface's meaning: evaluated rows are the masked softmax over allowed
// parents, other rows copy the input edges, and the rollout feeds these float32 probabilities
// back as soft edges.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "streak/eval/predictor.hpp"
#include "streak/model/gtm.hpp"

namespace streak::learn {

class GtmPredictor final : public eval::RelocationPredictor {
 public:
  // model must outlive the predictor; name is the one reports show ("streak", "finetuned", ...).
  GtmPredictor(model::Gtm<float>& model, std::string name);

  std::string name() const override { return name_; }
  // edges: N x N (one-hot or probabilities); returns N x N, the model's probabilities.
  Eigen::MatrixXf step(const Eigen::MatrixXf& edges, double time_min) override;

 private:
  model::Gtm<float>& model_;
  std::string name_;
};

// A GtmPredictor on its own copy of model's parameters: for an evaluation thread of its own
// (eval::evaluate_in_parallel), since a Gtm's forward pass uses the model's workspace.
std::unique_ptr<eval::RelocationPredictor> gtm_predictor_copy(const model::Gtm<float>& model,
                                                              std::string name);

}  // namespace streak::learn
