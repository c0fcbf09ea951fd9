// SPDX-License-Identifier: Apache-2.0
// BufferStore refuses damage: an empty file (unless asked to create), a foreign database, a file
// that fails quick_check, a directory; and a sample it cannot store is an error, not a silent skip.
#include "streak/store/buffer_store.hpp"

#include <cmath>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dds_test_support.hpp"

namespace streak::store {
namespace {

using ::testing::HasSubstr;

constexpr std::int32_t kNodes = 108;

class BufferStoreTest : public ::testing::Test {
 protected:
  std::filesystem::path db() const { return dir_.path() / "buffer.db"; }

  static StoredSample sample_at(std::int32_t day, std::int32_t index, double time_min) {
    StoredSample stored;
    stored.key = {0, day, index};
    stored.sample.time_min = time_min;
    stored.sample.before.assign(kNodes, 0);
    stored.sample.after.assign(kNodes, static_cast<std::int16_t>(index % kNodes));
    return stored;
  }

  // A closed database with `n` training samples of session 0.
  void make_database(std::int32_t n) const {
    auto store = BufferStore::open(db(), kNodes);
    ASSERT_TRUE(store.ok()) << store.error().message;
    ASSERT_TRUE((*store)->upsert_session(0, "household0").ok());
    for (std::int32_t i = 0; i < n; ++i) {
      auto inserted = (*store)->insert_sample(sample_at(i / 100, i % 100, 360.0 + i % 100));
      ASSERT_TRUE(inserted.ok()) << inserted.error().message;
    }
  }

  testing::TempDir dir_;
};

TEST_F(BufferStoreTest, AMissingFileIsCreatedAndReopensWithItsSamples) {
  make_database(250);
  auto store = BufferStore::open(db(), kNodes);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto n = (*store)->count_samples(0, scene::Split::kTrain);
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(*n, 250);
}

TEST_F(BufferStoreTest, AnEmptyFileIsRefusedUnlessCreateIsAsked) {
  std::ofstream(db()).close();  // what a truncation to 0 bytes leaves
  auto refused = BufferStore::open(db(), kNodes);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kStorage);
  EXPECT_THAT(refused.error().message, HasSubstr("buffer.db: the file is empty (0 bytes)"));
  EXPECT_THAT(refused.error().message, HasSubstr("--create"));
  EXPECT_EQ(std::filesystem::file_size(db()), 0U) << "a refused file is left as it was";

  auto created = BufferStore::open(db(), kNodes, /*initialise_empty_file=*/true);
  ASSERT_TRUE(created.ok()) << created.error().message;
  auto sessions = (*created)->sessions();
  ASSERT_TRUE(sessions.ok());
  EXPECT_TRUE(sessions->empty());
}

TEST_F(BufferStoreTest, AForeignSqliteDatabaseIsRefusedAndLeftAlone) {
  {
    auto foreign = Database::open(db());
    ASSERT_TRUE(foreign.ok());
    ASSERT_TRUE((*foreign)->exec("CREATE TABLE photos(id INTEGER PRIMARY KEY, name TEXT)").ok());
  }
  for (const bool create : {false, true}) {
    auto refused = BufferStore::open(db(), kNodes, create);
    ASSERT_FALSE(refused.ok());
    EXPECT_THAT(refused.error().message, HasSubstr("not a buffer database (no schema_info table)"));
  }
  auto foreign = Database::open(db());
  ASSERT_TRUE(foreign.ok());
  auto tables = (*foreign)->prepare("SELECT COUNT(*) FROM sqlite_schema WHERE type = 'table'");
  ASSERT_TRUE(tables.ok());
  ASSERT_TRUE(tables->step().ok());
  EXPECT_EQ(tables->column_int(0), 1) << "no buffer table was added to the foreign database";
}

TEST_F(BufferStoreTest, AFileThatIsNotADatabaseIsRefused) {
  std::ofstream(db()) << "session,day\n0,1\n";
  auto refused = BufferStore::open(db(), kNodes);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kStorage);
  EXPECT_THAT(refused.error().message, HasSubstr("buffer.db"));
}

TEST_F(BufferStoreTest, ADamagedDatabaseFailsQuickCheckAndIsRefused) {
  make_database(1000);  // about 30 pages of 16 KiB
  const std::uintmax_t size = std::filesystem::file_size(db());
  ASSERT_GT(size, 10U * 16384U);
  {
    std::fstream file(db(), std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(4 * 16384);
    const std::string garbage(3 * 16384, '\x5a');
    file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  auto refused = BufferStore::open(db(), kNodes);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kStorage);
  EXPECT_THAT(refused.error().message, HasSubstr("buffer.db: the database is damaged"));
  EXPECT_EQ(std::filesystem::file_size(db()), size);
}

TEST_F(BufferStoreTest, ADirectoryIsNotADatabase) {
  std::filesystem::create_directories(db());
  auto refused = BufferStore::open(db(), kNodes);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.error().message, HasSubstr("buffer.db: not a regular file"));
}

TEST_F(BufferStoreTest, ASampleThatCannotBeStoredIsAnErrorAndARedeliveryIsNot) {
  auto store = BufferStore::open(db(), kNodes);
  ASSERT_TRUE(store.ok());
  ASSERT_TRUE((*store)->upsert_session(0, "household0").ok());
  auto first = (*store)->insert_sample(sample_at(0, 1, 370.0));
  ASSERT_TRUE(first.ok());
  EXPECT_TRUE(*first);
  auto again = (*store)->insert_sample(sample_at(0, 1, 370.0));
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(*again) << "the same key again is a redelivery";
  // SQLite stores a NaN as NULL; INSERT OR IGNORE used to drop it without a word.
  auto nan = (*store)->insert_sample(sample_at(0, 2, std::nan("")));
  ASSERT_FALSE(nan.ok());
  EXPECT_THAT(nan.error().message, HasSubstr("NOT NULL"));
  auto n = (*store)->count_samples(0, scene::Split::kTrain);
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(*n, 1);
}

TEST_F(BufferStoreTest, HouseholdOfNamesTheSessionsOwner) {
  auto store = BufferStore::open(db(), kNodes);
  ASSERT_TRUE(store.ok());
  ASSERT_TRUE((*store)->upsert_session(3, "household3").ok());
  auto owner = (*store)->household_of(3);
  ASSERT_TRUE(owner.ok());
  EXPECT_EQ(owner->value_or(""), "household3");
  auto none = (*store)->household_of(4);
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
}

}  // namespace
}  // namespace streak::store
