// SPDX-License-Identifier: Apache-2.0
// Finite-difference checks, in double, of the hand-written GTM backward pass for EVERY parameter
// block: all coordinates on a small graph (N = 6, one-hot and soft edges), a sample of
// coordinates per block at HOMER size (N = 108) to keep the suite fast. The worst relative error
// per block is printed for the record (see check() for how steps and tiny gradients are handled).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "streak/model/edges.hpp"
#include "streak/model/gtm.hpp"
#include "synthetic_scene.hpp"

namespace streak::model {
namespace {

using testing::make_synthetic_scene;
using testing::random_soft_edges;

struct GradientError {
  double max_relative = 0.0;  // max over coordinates of the error defined in check()
  Eigen::Index worst = -1;
};

class GtmGradientTest : public ::testing::Test {
 protected:
  // Central differences at several steps. The loss is piecewise smooth (relu kinks, dense at
  // N = 108 where ~700k pre-activations move with a shared parameter), so a large step crosses
  // kinks while a small one drowns tiny gradients in roundoff (eps |L| / step). Each coordinate
  // takes the best agreement over the steps: a wrong gradient disagrees at every step.
  static constexpr double kSteps[] = {1e-4, 1e-5, 1e-6, 1e-7};
  // Coordinates whose gradient is below kFloor times the largest |gradient| are compared on
  // that absolute scale (their finite difference is mostly roundoff).
  static constexpr double kFloor = 1e-4;

  // Checks the listed coordinates of the analytic gradient at (edges, target, time) of L_model,
  // plus soft->weight L_soft when soft is given.
  static GradientError check(Gtm<double>& sut, const Eigen::MatrixXd& edges,
                             const scene::ParentVector& target, double time,
                             const std::vector<Eigen::Index>& coordinates,
                             const Gtm<double>::SoftTarget* soft) {
    Eigen::VectorXd grad(sut.n_params());
    if (soft != nullptr) {
      sut.loss_and_gradient(edges, target, *soft, time, grad);
    } else {
      sut.loss_and_gradient(edges, target, time, grad);
    }
    const double floor = kFloor * grad.cwiseAbs().maxCoeff();
    const auto loss_at = [&](Eigen::Index k, double value) {
      const double saved = sut.params()[k];
      sut.params()[k] = value;
      sut.forward(edges, time);
      const double loss =
          sut.loss(target) + (soft != nullptr ? soft->weight * sut.soft_loss(*soft) : 0.0);
      sut.params()[k] = saved;
      return loss;
    };
    GradientError error;
    for (const Eigen::Index k : coordinates) {
      double best = std::numeric_limits<double>::infinity();
      for (const double step : kSteps) {
        const double theta = sut.params()[k];
        const double numeric = (loss_at(k, theta + step) - loss_at(k, theta - step)) / (2.0 * step);
        const double scale = std::max({std::abs(grad[k]), std::abs(numeric), floor});
        best = std::min(best, std::abs(grad[k] - numeric) / scale);
      }
      if (best > error.max_relative) error = {best, k};
    }
    return error;
  }

  // Every block: all its coordinates, or `per_block` of them (first, last and random) if > 0.
  static void check_every_block(Gtm<double>& sut, const Eigen::MatrixXd& edges,
                                const scene::ParentVector& target, double time, int per_block,
                                double tolerance, const char* label,
                                const Gtm<double>::SoftTarget* soft = nullptr) {
    std::mt19937_64 rng(99);
    for (const BlockInfo& block : sut.layout().blocks()) {
      std::vector<Eigen::Index> coordinates;
      if (per_block <= 0 || block.size() <= per_block) {
        for (Eigen::Index k = 0; k < block.size(); ++k) coordinates.push_back(block.offset + k);
      } else {
        coordinates = {block.offset, block.offset + block.size() - 1};
        while (static_cast<int>(coordinates.size()) < per_block) {
          coordinates.push_back(
              block.offset +
              static_cast<Eigen::Index>(rng() % static_cast<std::uint64_t>(block.size())));
        }
      }
      const GradientError error = check(sut, edges, target, time, coordinates, soft);
      std::printf("[ gradient ] %-12s %-3s max relative error %.2e (%zu coordinates)\n", label,
                  std::string(block.name).c_str(), error.max_relative, coordinates.size());
      EXPECT_LE(error.max_relative, tolerance)
          << label << " block " << block.name << " worst coordinate " << error.worst;
    }
  }
};

TEST_F(GtmGradientTest, EveryBlockMatchesFiniteDifferencesOnSmallOneHotGraph) {
  const auto scene = make_synthetic_scene(6, 1);
  Gtm<double> sut(DynamicMask::from_movable(scene.movable), 5);
  std::mt19937_64 rng(2);
  const auto sample = scene.random_sample(rng);
  check_every_block(sut, one_hot_edges<double>(sample.before), sample.after, sample.time_min, 0,
                    1e-5, "N=6 one-hot");
}

TEST_F(GtmGradientTest, EveryBlockMatchesFiniteDifferencesOnSmallSoftGraph) {
  const auto scene = make_synthetic_scene(6, 4);
  Gtm<double> sut(DynamicMask::from_movable(scene.movable), 6);
  std::mt19937_64 rng(3);
  const auto sample = scene.random_sample(rng);
  check_every_block(sut, random_soft_edges<double>(scene, rng), sample.after, 700.0, 0, 1e-5,
                    "N=6 soft");
}

TEST_F(GtmGradientTest, EveryBlockMatchesFiniteDifferencesAtHomerSize) {
  const auto scene = make_synthetic_scene(108, 7);
  Gtm<double> sut(DynamicMask::from_movable(scene.movable), 8);
  std::mt19937_64 rng(5);
  const auto sample = scene.random_sample(rng);
  check_every_block(sut, one_hot_edges<double>(sample.before), sample.after, sample.time_min, 5,
                    1e-5, "N=108");
}

TEST_F(GtmGradientTest, DistillationTermMatchesFiniteDifferences) {
  const auto scene = make_synthetic_scene(6, 5);
  const DynamicMask mask = DynamicMask::from_movable(scene.movable);
  Gtm<double> sut(mask, 12);
  Gtm<double> teacher(mask, 13);  // another model: its distributions differ from sut's
  std::mt19937_64 rng(4);
  const auto sample = scene.random_sample(rng);
  const Eigen::MatrixXd edges = one_hot_edges<double>(sample.before);
  const detail::RowMatrixX<double> q = teacher.forward(edges, sample.time_min).probabilities;
  const Gtm<double>::SoftTarget soft{q.data(), 0.7};
  sut.forward(edges, sample.time_min);
  EXPECT_GT(sut.soft_loss(soft), 0.0);
  check_every_block(sut, edges, sample.after, sample.time_min, 0, 1e-5, "N=6 distill", &soft);
}

TEST_F(GtmGradientTest, DistillationTowardItselfAddsNothing) {
  // q = p: the soft term's gradient alpha (p - q) is exactly zero.
  const auto scene = make_synthetic_scene(12, 6);
  const DynamicMask mask = DynamicMask::from_movable(scene.movable);
  Gtm<float> sut(mask, 2);
  Gtm<float> teacher(mask, sut.params());
  std::mt19937_64 rng(6);
  const auto sample = scene.random_sample(rng);
  const Eigen::MatrixXf edges = one_hot_edges<float>(sample.before);
  Eigen::VectorXf plain(sut.n_params()), distilled(sut.n_params());
  sut.loss_and_gradient(edges, sample.after, sample.time_min, plain);
  const Gtm<float>::SoftTarget soft{teacher.forward(edges, sample.time_min).probabilities.data(),
                                    3.0f};
  sut.loss_and_gradient(edges, sample.after, soft, sample.time_min, distilled);
  EXPECT_EQ(plain, distilled);
}

TEST_F(GtmGradientTest, FloatGradientAgreesWithDoubleGradient) {
  const auto scene = make_synthetic_scene(30, 2);
  Gtm<double> reference(DynamicMask::from_movable(scene.movable), 3);
  Gtm<float> sut(DynamicMask::from_movable(scene.movable), 3);
  std::mt19937_64 rng(8);
  const auto sample = scene.random_sample(rng);
  Eigen::VectorXd grad_double(reference.n_params());
  Eigen::VectorXf grad_float(sut.n_params());
  reference.loss_and_gradient(one_hot_edges<double>(sample.before), sample.after, sample.time_min,
                              grad_double);
  sut.loss_and_gradient(one_hot_edges<float>(sample.before), sample.after, sample.time_min,
                        grad_float);
  const double scale = grad_double.cwiseAbs().maxCoeff();
  EXPECT_LE((grad_float.cast<double>() - grad_double).cwiseAbs().maxCoeff(), 1e-4 * scale);
}

TEST_F(GtmGradientTest, GradientIsOverwrittenNotAccumulated) {
  const auto scene = make_synthetic_scene(10, 3);
  Gtm<double> sut(DynamicMask::from_movable(scene.movable), 1);
  std::mt19937_64 rng(1);
  const auto sample = scene.random_sample(rng);
  const Eigen::MatrixXd edges = one_hot_edges<double>(sample.before);
  Eigen::VectorXd clean(sut.n_params());
  sut.loss_and_gradient(edges, sample.after, sample.time_min, clean);
  Eigen::VectorXd dirty = Eigen::VectorXd::Constant(sut.n_params(), 123.0);
  sut.loss_and_gradient(edges, sample.after, sample.time_min, dirty);
  EXPECT_EQ(clean, dirty);
}

}  // namespace
}  // namespace streak::model
