// SPDX-License-Identifier: Apache-2.0
// HOMER: both forms reproduce README's per-household statistics exactly, and the raw form's rows
// equal the compact event logs row for row. Skipped when ../shared/homer is absent.
#include <array>

#include <gtest/gtest.h>

#include "streak/scene/dataset.hpp"

namespace streak::scene {
namespace {

struct Expected {
  std::int32_t nodes;
  std::int32_t movable;
  std::size_t train_samples;
  std::size_t test_samples;
};

constexpr std::array<Expected, 5> kReadme{{{61, 37, 5503, 1105},
                                           {62, 39, 5091, 979},
                                           {66, 40, 5483, 1123},
                                           {63, 40, 4865, 1006},
                                           {61, 37, 5026, 1016}}};

std::size_t n_samples(const std::vector<Day>& days) {
  std::size_t n = 0;
  for (const Day& day : days) n += day.samples.size();
  return n;
}

class HomerCountsTest : public ::testing::TestWithParam<DatasetForm> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(dir_)) {
      GTEST_SKIP() << "../shared/homer not found: HOMER count test skipped";
    }
  }
  const std::filesystem::path dir_ = std::filesystem::path(STREAK_SHARED_DIR) / "homer";
};

TEST_P(HomerCountsTest, ReproducesTheReadmeStatistics) {
  const auto sut = load_dataset(dir_, LoadOptions{GetParam(), kDefaultDtMin});
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->form, GetParam());
  EXPECT_EQ(sut->vocabulary.size(), 108);
  ASSERT_EQ(sut->households.size(), kReadme.size());
  for (std::size_t h = 0; h < kReadme.size(); ++h) {
    const Household& household = sut->households[h];
    SCOPED_TRACE(household.name);
    EXPECT_EQ(household.name, "household" + std::to_string(h));
    EXPECT_EQ(household.nodes.size(), kReadme[h].nodes);
    EXPECT_EQ(household.nodes.n_movable(), kReadme[h].movable);
    EXPECT_EQ(household.train.size(), 50U);
    EXPECT_EQ(household.test.size(), 10U);
    EXPECT_EQ(n_samples(household.train), kReadme[h].train_samples);
    EXPECT_EQ(n_samples(household.test), kReadme[h].test_samples);
  }
}

INSTANTIATE_TEST_SUITE_P(BothForms, HomerCountsTest,
                         ::testing::Values(DatasetForm::kCompact, DatasetForm::kRaw),
                         [](const auto& param_info) {
                           return std::string(form_name(param_info.param));
                         });

class HomerFormsTest : public HomerCountsTest {};

TEST_F(HomerFormsTest, RawRowsEqualTheCompactEventLogs) {
  for (const char* household : {"household0", "household3"}) {
    SCOPED_TRACE(household);
    const auto compact = list_day_logs(dir_, household, DatasetForm::kCompact);
    const auto raw = list_day_logs(dir_, household, DatasetForm::kRaw);
    ASSERT_TRUE(compact.ok()) << compact.error().message;
    ASSERT_TRUE(raw.ok()) << raw.error().message;
    ASSERT_EQ(compact->size(), raw->size());
    for (std::size_t d = 0; d < compact->size(); ++d) {
      const DayLog& a = (*compact)[d];
      const DayLog& b = (*raw)[d];
      ASSERT_EQ(a.split, b.split);
      ASSERT_EQ(a.index, b.index);
      EXPECT_EQ(a.first_time_min, b.first_time_min);
      EXPECT_EQ(a.last_time_min, b.last_time_min);
      ASSERT_EQ(a.observations.size(), b.observations.size()) << a.source;
      for (std::size_t r = 0; r < a.observations.size(); ++r) {
        const Observation& x = a.observations[r];
        const Observation& y = b.observations[r];
        ASSERT_TRUE(x.time_min == y.time_min && x.object_id == y.object_id &&
                    x.relation == y.relation && x.location_id == y.location_id)
            << a.where(r) << " vs " << b.where(r);
      }
    }
  }
}

}  // namespace
}  // namespace streak::scene
