// SPDX-License-Identifier: Apache-2.0
// The paired t-test (see stats.hpp), with Boost.Math's Student t distribution.
#include "streak/experiment/stats.hpp"

#include <boost/math/distributions/students_t.hpp>

namespace streak::experiment {

PairedTest paired_t_test(const std::vector<double>& differences) {
  PairedTest test;
  const MeanSd d = mean_sd(differences);
  test.n = d.n;
  test.mean_difference = d.mean;
  test.sd_difference = d.sd;
  if (d.n < 2 || !(d.sd > 0.0)) return test;
  test.t = d.mean / (d.sd / std::sqrt(static_cast<double>(d.n)));
  const boost::math::students_t distribution(static_cast<double>(d.n - 1));
  test.p = 2.0 * boost::math::cdf(boost::math::complement(distribution, std::abs(test.t)));
  return test;
}

}  // namespace streak::experiment
