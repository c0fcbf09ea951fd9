// SPDX-License-Identifier: Apache-2.0
// The checkpoint format: bit-exact round trips, the documented header layout, and one test per
// corrupt-file error (each must name the file).
#include "streak/model/checkpoint.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace streak::model {
namespace {

namespace fs = std::filesystem;

Eigen::VectorXf random_vector(Eigen::Index size, std::uint64_t seed) {
  std::mt19937 rng(static_cast<std::uint32_t>(seed));
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  Eigen::VectorXf values(size);
  for (auto& value : values) value = uniform(rng);
  return values;
}

bool bitwise_equal(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

class CheckpointTest : public ::testing::Test {
 protected:
  CheckpointTest()
      : dir_(fs::temp_directory_path() /
             ("streak_checkpoint_test_" +
              std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name())),
        path_(dir_ / "model.strk") {
    fs::create_directories(dir_);
    const Eigen::Index n = ParamLayout(kNodes).n_params();
    full_.n_nodes = kNodes;
    full_.params = random_vector(n, 1);
    full_.adam = AdamState<float>{random_vector(n, 2), random_vector(n, 3).cwiseAbs(), 4321};
    full_.fisher = random_vector(n, 4).cwiseAbs();
    full_.anchor = random_vector(n, 5);
  }
  ~CheckpointTest() override { fs::remove_all(dir_); }

  std::vector<char> bytes() const {
    std::ifstream file(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  }
  void write(const std::vector<char>& data) const {
    std::ofstream file(path_, std::ios::binary | std::ios::trunc);
    file.write(data.data(), static_cast<std::streamsize>(data.size()));
  }
  static void put_u32(std::vector<char>& data, std::size_t at, std::uint32_t value) {
    for (int k = 0; k < 4; ++k)
      data[at + static_cast<std::size_t>(k)] = static_cast<char>(value >> (8 * k));
  }
  // Loads path_ and expects failure with code whose message names the file and contains what.
  void expect_error(ErrorCode code, const std::string& what) const {
    const Result<Checkpoint> result = load_checkpoint(path_);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().code, code) << result.error().message;
    EXPECT_NE(result.error().message.find(path_.string()), std::string::npos)
        << result.error().message;
    EXPECT_NE(result.error().message.find(what), std::string::npos) << result.error().message;
  }

  static constexpr std::int32_t kNodes = 5;
  fs::path dir_;
  fs::path path_;
  Checkpoint full_;
};

TEST_F(CheckpointTest, RoundTripIsBitExact) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  const Result<Checkpoint> sut = load_checkpoint(path_);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->n_nodes, kNodes);
  EXPECT_TRUE(bitwise_equal(sut->params, full_.params));
  ASSERT_TRUE(sut->adam.has_value());
  EXPECT_TRUE(bitwise_equal(sut->adam->m, full_.adam->m));
  EXPECT_TRUE(bitwise_equal(sut->adam->v, full_.adam->v));
  EXPECT_EQ(sut->adam->step, 4321);
  EXPECT_TRUE(bitwise_equal(*sut->fisher, *full_.fisher));
  EXPECT_TRUE(bitwise_equal(*sut->anchor, *full_.anchor));
  EXPECT_FALSE(fs::exists(path_.string() + ".tmp"));
}

TEST_F(CheckpointTest, RoundTripWithoutOptionalBlocksLeavesThemEmpty) {
  Checkpoint params_only{kNodes, full_.params, std::nullopt, std::nullopt, std::nullopt};
  ASSERT_TRUE(save_checkpoint(path_, params_only).ok());
  const Result<Checkpoint> sut = load_checkpoint(path_);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_TRUE(bitwise_equal(sut->params, full_.params));
  EXPECT_FALSE(sut->adam || sut->fisher || sut->anchor);
}

TEST_F(CheckpointTest, HeaderFollowsTheDocumentedLayout) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  const std::vector<char> data = bytes();
  const auto n_params = static_cast<std::size_t>(ParamLayout(kNodes).n_params());
  // 36-byte header, 5 blocks of (4 + name + 8 + 4 n_params) bytes.
  const std::size_t names = 6 + 6 + 6 + 6 + 6;  // params adam_m adam_v fisher anchor
  EXPECT_EQ(data.size(), 36 + 5 * (4 + 8 + 4 * n_params) + names);
  EXPECT_EQ(std::string(data.data(), 4), "STRK");
  EXPECT_EQ(data[4], 1);  // version, little-endian
  EXPECT_EQ(data[8], kNodes);
  EXPECT_EQ(data[12], kHidden);
  EXPECT_EQ(data[32], 5);  // n_blocks
  EXPECT_EQ(std::string(data.data() + 40, 6), "params");
  float first = 0.0f;
  std::memcpy(&first, data.data() + 54, 4);  // this host is little-endian (x86-64)
  EXPECT_EQ(first, full_.params[0]);
}

TEST_F(CheckpointTest, MissingFileIsAnIoError) { expect_error(ErrorCode::kIo, "cannot open"); }

TEST_F(CheckpointTest, WrongMagicIsAParseError) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  data[0] = 'X';
  write(data);
  expect_error(ErrorCode::kParse, "not a STREAK checkpoint");
}

TEST_F(CheckpointTest, UnsupportedVersionIsAParseError) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  put_u32(data, 4, 2);
  write(data);
  expect_error(ErrorCode::kParse, "version 2");
}

TEST_F(CheckpointTest, OtherHiddenWidthIsAValidationError) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  put_u32(data, 12, 32);
  write(data);
  expect_error(ErrorCode::kValidation, "hidden width 32");
}

TEST_F(CheckpointTest, NodeCountThatDisagreesWithNParamsIsASizeMismatch) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  put_u32(data, 8, kNodes + 1);
  write(data);
  expect_error(ErrorCode::kValidation, "size mismatch");
}

TEST_F(CheckpointTest, BlockOfTheWrongLengthIsASizeMismatch) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  put_u32(data, 46,
          static_cast<std::uint32_t>(ParamLayout(kNodes).n_params() - 1));  // params count
  write(data);
  expect_error(ErrorCode::kValidation, "block 'params'");
}

TEST_F(CheckpointTest, TruncatedFileNamesThePathAndTheField) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  const std::vector<char> data = bytes();
  const std::vector<std::pair<std::size_t, std::string>> cuts = {
      {2, "the magic"},
      {6, "the version"},
      {20, "n_params"},
      {34, "n_blocks"},
      {43, "a block name"},
      {50, "the count of block 'params'"},
      {60, "the values of block 'params'"},
      {data.size() - 1, "the values of block 'anchor'"}};
  for (const auto& [size, field] : cuts) {
    write(std::vector<char>(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(size)));
    SCOPED_TRACE(field);
    expect_error(ErrorCode::kParse, "truncated checkpoint");
    expect_error(ErrorCode::kParse, field);
  }
}

TEST_F(CheckpointTest, TrailingBytesAreAParseError) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  data.push_back(0);
  write(data);
  expect_error(ErrorCode::kParse, "unexpected bytes");
}

TEST_F(CheckpointTest, UnknownBlockIsAParseError) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  std::memcpy(data.data() + 40, "paramz", 6);
  write(data);
  expect_error(ErrorCode::kParse, "unknown block 'paramz'");
}

TEST_F(CheckpointTest, DuplicateBlockIsAParseError) {
  ASSERT_TRUE(save_checkpoint(path_, full_).ok());
  std::vector<char> data = bytes();
  const std::size_t second_name =
      36 + 4 + 6 + 8 + 4 * static_cast<std::size_t>(full_.params.size()) + 4;
  std::memcpy(data.data() + second_name, "params", 6);  // adam_m renamed params
  write(data);
  expect_error(ErrorCode::kParse, "appears twice");
}

TEST_F(CheckpointTest, SaveRejectsAVectorOfTheWrongSize) {
  Checkpoint broken = full_;
  broken.fisher = Eigen::VectorXf::Zero(3);
  const Status sut = save_checkpoint(path_, broken);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_NE(sut.error().message.find("block 'fisher'"), std::string::npos);
  EXPECT_FALSE(fs::exists(path_));
}

TEST_F(CheckpointTest, LayoutCheckRejectsAnotherVocabulary) {
  EXPECT_TRUE(check_checkpoint_layout(full_, ParamLayout(kNodes)).ok());
  const Status sut = check_checkpoint_layout(full_, ParamLayout(kNodes + 1));
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
}

}  // namespace
}  // namespace streak::model
