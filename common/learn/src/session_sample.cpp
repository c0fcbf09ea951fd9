// SPDX-License-Identifier: Apache-2.0
// Keys and views of a household's training samples (see session_sample.hpp).
#include "streak/learn/session_sample.hpp"

#include <algorithm>

#include "streak/core/check.hpp"

namespace streak::learn {

std::vector<SessionSample> session_samples(const scene::Household& household,
                                           std::int32_t session) {
  std::vector<SessionSample> samples;
  std::size_t n = 0;
  for (const scene::Day& day : household.train) n += day.samples.size();
  samples.reserve(n);
  for (std::size_t d = 0; d < household.train.size(); ++d) {
    const scene::Day& day = household.train[d];
    for (std::size_t i = 0; i < day.samples.size(); ++i) {
      samples.push_back(SessionSample{SampleKey{session, day.index, static_cast<std::int32_t>(i)},
                                      &day.samples[i]});
    }
  }
  return samples;
}

const scene::Sample* find_sample(const scene::Household& household, const SampleKey& key) {
  const auto day = std::find_if(household.train.begin(), household.train.end(),
                                [&key](const scene::Day& d) { return d.index == key.day; });
  if (day == household.train.end()) return nullptr;
  if (key.index < 0 || static_cast<std::size_t>(key.index) >= day->samples.size()) return nullptr;
  return &day->samples[static_cast<std::size_t>(key.index)];
}

}  // namespace streak::learn
