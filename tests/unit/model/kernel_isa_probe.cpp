// SPDX-License-Identifier: Apache-2.0
// Test helper for kernel_dispatch_test: prints "<kernel isa> <loss> <gradient norm>" of one
// GTM loss-and-gradient at N = 108, from whichever copy of streak_model the loader chose.
#include <cstdio>
#include <random>
#include <string>

#include "streak/model/edges.hpp"
#include "streak/model/gtm.hpp"
#include "streak/model/kernel_isa.hpp"
#include "synthetic_scene.hpp"

int main() {
  using namespace streak::model;
  const auto scene = testing::make_synthetic_scene(108, 1);
  Gtm<float> model(DynamicMask::from_movable(scene.movable), 42);
  std::mt19937_64 rng(7);
  const auto sample = scene.random_sample(rng);
  Eigen::VectorXf gradient(model.n_params());
  const float loss = model.loss_and_gradient(one_hot_edges<float>(sample.before), sample.after,
                                             sample.time_min, gradient);
  std::printf("%s %.9g %.9g\n", std::string(kernel_isa()).c_str(), static_cast<double>(loss),
              static_cast<double>(gradient.norm()));
  return 0;
}
