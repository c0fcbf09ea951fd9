// SPDX-License-Identifier: Apache-2.0
// Raw form: reader.py's _sparsify on hand-made graphs, a hand-made gzipped routine turned into
// rows (clothes dropped, last graph ignored), its validation errors naming file and graph, and a
// raw dataset without union_nodes.csv loading through load_dataset.
#include "streak/scene/raw_reader.hpp"

#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include "scene_fixture.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/limits.hpp"

namespace streak::scene {
namespace {

using ::testing::HasSubstr;

class SparsifyTest : public ::testing::Test {};

TEST_F(SparsifyTest, KeepsOnlyTheMostSpecificContainer) {
  // 0 room; 1 cabinet in 0; 2 drawer in 1; 3 spoon in 2, 1 and 0; 4 table in 0; 5 plate on 4, in 0.
  const std::vector<RawEdge> edges{
      {1, 0, Relation::kInside}, {2, 1, Relation::kInside}, {3, 2, Relation::kInside},
      {3, 1, Relation::kInside}, {3, 0, Relation::kInside}, {4, 0, Relation::kInside},
      {5, 4, Relation::kOn},     {5, 0, Relation::kInside},
  };
  const SparseGraph sut = sparsify(6, edges);
  EXPECT_EQ(sut.parent, (std::vector<std::int32_t>{-1, 0, 1, 2, 0, 4}));
  EXPECT_EQ(sut.n_parents, (std::vector<std::int32_t>{0, 1, 1, 1, 1, 1}));
  EXPECT_EQ(sut.relation[3], Relation::kInside);
  EXPECT_EQ(sut.relation[5], Relation::kOn);
}

TEST_F(SparsifyTest, TransitiveAncestorReachedOnlyThroughTheClosureIsRemoved) {
  // 3 is on 2 and inside 0; 2 is in 1, 1 in 0: 0 is an ancestor of 2, so 3 keeps only 2.
  const std::vector<RawEdge> edges{{1, 0, Relation::kInside},
                                   {2, 1, Relation::kInside},
                                   {3, 2, Relation::kOn},
                                   {3, 0, Relation::kInside}};
  const SparseGraph sut = sparsify(4, edges);
  EXPECT_EQ(sut.parent[3], 2);
  EXPECT_EQ(sut.n_parents[3], 1);
}

TEST_F(SparsifyTest, InsideWinsWhenBothRelationsLeadToTheParent) {
  const std::vector<RawEdge> edges{
      {1, 0, Relation::kInside}, {2, 1, Relation::kOn}, {2, 1, Relation::kInside}};
  EXPECT_EQ(sparsify(3, edges).relation[2], Relation::kInside);
}

TEST_F(SparsifyTest, UnrelatedContainersGiveTwoParents) {
  const std::vector<RawEdge> edges{{1, 0, Relation::kInside},
                                   {2, 0, Relation::kInside},
                                   {3, 1, Relation::kOn},
                                   {3, 2, Relation::kOn}};
  const SparseGraph sut = sparsify(4, edges);
  EXPECT_EQ(sut.n_parents[3], 2);
}

TEST_F(SparsifyTest, WorksBeyondSixtyFourNodes) {
  // A chain 0 <- 1 <- ... <- 99 with every node also linked straight to the root.
  std::vector<RawEdge> edges;
  for (std::int32_t i = 1; i < 100; ++i) {
    edges.push_back({i, i - 1, Relation::kInside});
    if (i > 1) edges.push_back({i, 0, Relation::kOn});
  }
  const SparseGraph sut = sparsify(100, edges);
  for (std::int32_t i = 1; i < 100; ++i) {
    EXPECT_EQ(sut.parent[static_cast<std::size_t>(i)], i - 1);
    EXPECT_EQ(sut.n_parents[static_cast<std::size_t>(i)], 1);
  }
}

std::string edge(int from, const char* relation, int to) {
  return fmt::format(R"({{"from_id": {}, "relation_type": "{}", "to_id": {}}})", from, relation,
                     to);
}

std::string graph(const std::vector<std::string>& edges) {
  std::string text =
      R"({"nodes": [{"id": 1, "class_name": "kitchen", "properties": ["A", "]"]}], "edges": [)";
  for (std::size_t i = 0; i < edges.size(); ++i) text += (i > 0 ? ", " : "") + edges[i];
  return text + "]}";
}

// Kitchen 1, cabinet 3, table 2, mug 10, and a clothes_shirt 50 that the reader drops.
const std::string kClasses = R"({"nodes": [
  {"id": 1, "class_name": "kitchen", "category": "Rooms"},
  {"id": 3, "class_name": "cabinet", "category": "Furniture"},
  {"id": 2, "class_name": "table", "category": "Furniture"},
  {"id": 50, "class_name": "clothes_shirt", "category": "Clothes"},
  {"id": 10, "class_name": "mug", "category": "Props"}], "edges": ["INSIDE", "ON"]})";

std::vector<std::string> furniture_edges() {
  return {edge(3, "INSIDE", 1), edge(2, "INSIDE", 1), edge(50, "INSIDE", 3)};
}

std::vector<std::string> with(std::vector<std::string> edges,
                              const std::vector<std::string>& more) {
  edges.insert(edges.end(), more.begin(), more.end());
  return edges;
}

class RawReaderTest : public ::testing::Test {
 protected:
  std::filesystem::path write_gz(const std::string& name, const std::string& text) const {
    const auto path = scratch_.path() / name;
    std::filesystem::create_directories(path.parent_path());
    gzFile file = gzopen(path.c_str(), "wb");
    EXPECT_NE(file, nullptr);
    gzwrite(file, text.data(), static_cast<unsigned>(text.size()));
    gzclose(file);
    return path;
  }
  // times [400, 410.5, 420]: the mug goes from the cabinet to the table (INSIDE and ON it, so
  // INSIDE), then only changes its relation; the final graph puts it back and is ignored.
  std::string good_routine() const {
    return R"({"times": [400, 410.5, 420], "graphs": [)" +
           graph(with(furniture_edges(),
                      {edge(10, "INSIDE", 3), edge(10, "INSIDE", 1), edge(10, "CLOSE", 2)})) +
           ", " +
           graph(with(furniture_edges(),
                      {edge(10, "ON", 2), edge(10, "INSIDE", 2), edge(10, "ON", 1)})) +
           ", " + graph(with(furniture_edges(), {edge(10, "ON", 2)})) + ", " +
           graph(with(furniture_edges(), {edge(10, "INSIDE", 3)})) + R"(], "extra": {"a": [1]}})";
  }
  RawClasses classes() const {
    auto classes = read_raw_classes(scratch_.write("classes.json", kClasses));
    EXPECT_TRUE(classes.ok());
    return *classes;
  }
  std::vector<Node> nodes() const { return classes().nodes; }
  // The routine read against kClasses' household.
  Result<RawRoutine> read(const std::filesystem::path& path) const {
    const RawClasses household = classes();
    return read_raw_routine(path, household.nodes, household.dropped_ids);
  }
  testing::ScratchDir scratch_;
};

TEST_F(RawReaderTest, ClassesDropClothesAndSetMovable) {
  const auto sut = classes();
  ASSERT_EQ(sut.nodes.size(), 4U);
  EXPECT_EQ(sut.nodes[3].class_name, "mug");
  EXPECT_TRUE(sut.nodes[3].movable);
  EXPECT_FALSE(sut.nodes[1].movable);
  EXPECT_EQ(sut.dropped_ids, std::vector<std::int32_t>{50});
}

TEST_F(RawReaderTest, RoutineBecomesFirstRowsAndChangeRows) {
  const auto household = nodes();
  const auto path = write_gz("routines_train/000.json.gz", good_routine());
  const auto routine = read(path);
  ASSERT_TRUE(routine.ok()) << routine.error().message;
  ASSERT_EQ(routine->graphs.size(), 3U);  // g_K dropped
  const DayLog sut = raw_routine_to_day_log(*routine, household, Split::kTrain, 0, "r");
  EXPECT_DOUBLE_EQ(sut.first_time_min, 400.0);
  EXPECT_DOUBLE_EQ(sut.last_time_min, 420.0);
  ASSERT_EQ(sut.observations.size(), 5U);
  EXPECT_EQ(sut.observations[0].object_id, 3);
  EXPECT_EQ(sut.observations[2].object_id, 10);
  EXPECT_EQ(sut.observations[2].location_id, 3);
  EXPECT_EQ(sut.observations[3].time_min, 410.5);
  EXPECT_EQ(sut.observations[3].location_id, 2);
  EXPECT_EQ(sut.observations[3].relation, Relation::kInside);
  EXPECT_EQ(sut.observations[4].time_min, 420.0);  // relation change only: INSIDE -> ON
  EXPECT_EQ(sut.observations[4].location_id, 2);
  EXPECT_EQ(sut.observations[4].relation, Relation::kOn);
  EXPECT_EQ(sut.where(3), "r: graph 1");
}

TEST_F(RawReaderTest, NodeWithoutParentNamesFileAndGraph) {
  const auto path = write_gz("bad.json.gz",
                             R"({"times": [400, 410], "graphs": [)" +
                                 graph(with(furniture_edges(), {edge(10, "ON", 2)})) + ", " +
                                 graph(furniture_edges()) + ", " + graph(furniture_edges()) + "]}");
  const auto sut = read(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_THAT(sut.error().message, HasSubstr("bad.json.gz: graph 1: node 10 (mug) has no parents"));
}

TEST_F(RawReaderTest, NodeWithTwoParentsNamesFileAndGraph) {
  const auto path =
      write_gz("bad.json.gz",
               R"({"times": [400], "graphs": [)" +
                   graph(with(furniture_edges(), {edge(10, "ON", 2), edge(10, "INSIDE", 3)})) +
                   ", " + graph(furniture_edges()) + "]}");
  const auto sut = read(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message,
              HasSubstr("bad.json.gz: graph 0: node 10 (mug) has two or more parents"));
}

TEST_F(RawReaderTest, GraphCountOtherThanTimesPlusOneNamesFile) {
  // Two times need g_0, g_1 and the final g_2: both one graph fewer and one more are refused.
  for (const int n_graphs : {2, 4}) {
    std::string text = R"({"times": [400, 410], "graphs": [)";
    for (int k = 0; k < n_graphs; ++k) {
      text += (k > 0 ? ", " : "") + graph(with(furniture_edges(), {edge(10, "ON", 2)}));
    }
    const auto path = write_gz("count.json.gz", text + "]}");
    const auto sut = read(path);
    ASSERT_FALSE(sut.ok()) << n_graphs << " graphs";
    EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
    EXPECT_THAT(sut.error().message,
                HasSubstr(fmt::format("count.json.gz: {} graphs for 2 times", n_graphs)));
  }
}

TEST_F(RawReaderTest, EdgeToAnUnknownNodeNamesFileGraphAndId) {
  // Node 77 is in no list of the household, on a CLOSE edge the reader would otherwise drop.
  const auto path = write_gz(
      "unknown.json.gz",
      R"({"times": [400, 410], "graphs": [)" + graph(with(furniture_edges(), {edge(10, "ON", 2)})) +
          ", " + graph(with(furniture_edges(), {edge(10, "ON", 2), edge(10, "CLOSE", 77)})) + ", " +
          graph(with(furniture_edges(), {edge(10, "ON", 2)})) + "]}");
  const auto sut = read(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_THAT(sut.error().message,
              HasSubstr("unknown.json.gz: graph 1: edge 4: to_id 77 is not a node of the "
                        "household"));
}

TEST_F(RawReaderTest, EdgeIdThatIsNoInt32OrMissingNamesFileGraphAndEdge) {
  // 1e300 and 2.5 are numbers but no node id (and 1e300 cannot even be cast to one).
  for (const auto& [from, shown] :
       {std::pair{"1e300", "1e+300"}, {"2.5", "2.5"}, {"-3000000000", "-3000000000"}}) {
    const auto path = write_gz(
        "id.json.gz", R"({"times": [400], "graphs": [{"edges": [{"from_id": )" + std::string(from) +
                          R"(, "relation_type": "ON", "to_id": 2}]}, )" + graph(furniture_edges()) +
                          "]}");
    const auto sut = read(path);
    ASSERT_FALSE(sut.ok()) << from;
    EXPECT_THAT(sut.error().message,
                HasSubstr("id.json.gz: graph 0: edge 0: from_id " + std::string(shown)))
        << from;
  }
  const auto path =
      write_gz("no_id.json.gz",
               R"({"times": [400], "graphs": [{"edges": [{"relation_type": "ON", "to_id": 2}]}, )" +
                   graph(furniture_edges()) + "]}");
  const auto sut = read(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, HasSubstr("no_id.json.gz: graph 0: edge 0 has no from_id"));
}

TEST_F(RawReaderTest, TimeAndGraphCountsStopAtTheDayLimitWhileScanning) {
  // One more than a day may have: refused as scanned, before the count comparison (and before a
  // list of empty graphs could grow to gigabytes).
  std::string times = R"({"times": [)";
  for (std::int32_t k = 0; k <= kMaxStatesPerDay; ++k) times += k > 0 ? ", 400" : "400";
  auto sut = read(write_gz("times.json.gz", times + R"(], "graphs": []})"));
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kValidation);
  EXPECT_THAT(sut.error().message, HasSubstr("times.json.gz: more than 65536 times"));

  std::string graphs = R"({"graphs": [{})";
  for (std::int32_t k = 0; k <= kMaxStatesPerDay; ++k) graphs += ", {}";
  sut = read(write_gz("graphs.json.gz", graphs + R"(], "times": [400]})"));
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, HasSubstr("graphs.json.gz: more than 65537 graphs"));
}

TEST_F(RawReaderTest, TruncatedDocumentFails) {
  const std::string text = good_routine();
  const auto path = write_gz("cut.json.gz", text.substr(0, text.size() / 2));
  const auto sut = read(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kParse);
  EXPECT_THAT(sut.error().message, HasSubstr("cut.json.gz: byte"));
}

TEST_F(RawReaderTest, MalformedClassesFailWithoutThrowing) {
  const auto sut =
      read_raw_classes(scratch_.write("bad_classes.json", R"({"nodes": [{"id": "x"}]})"));
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, HasSubstr("bad_classes.json"));
}

TEST_F(RawReaderTest, RawDatasetWithoutUnionFileBuildsItsVocabulary) {
  scratch_.write("household0/classes.json", kClasses);
  write_gz("household0/routines_train/000.json.gz", good_routine());
  write_gz("household0/routines_test/000.json.gz", good_routine());
  const auto sut = load_dataset(scratch_.path());
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  EXPECT_EQ(sut->form, DatasetForm::kRaw);
  EXPECT_EQ(sut->vocabulary.size(), 4);
  EXPECT_EQ(sut->vocabulary.initial_state(), (ParentVector{kNoParent, 0, 0, 1}));
  ASSERT_EQ(sut->households.size(), 1U);
  // Grid 400, 410, 420 (< 420 + 10): 2 samples; the mug is on the table from 410.5 on.
  ASSERT_EQ(sut->households[0].train.size(), 1U);
  const Day& day = sut->households[0].train[0];
  ASSERT_EQ(day.samples.size(), 2U);
  EXPECT_EQ(day.samples[1].before[3], 1);
  EXPECT_EQ(day.samples[1].after[3], 2);
  EXPECT_EQ(day.n_moves, 2);
  EXPECT_EQ(sut->households[0].home[3], 1);
}

TEST_F(RawReaderTest, FilesAroundTheReadChunkSizesAreReadWhole) {
  // read_gz_file reads 16 KiB first, then 1 MiB at a time: a document ending on either side of
  // those boundaries, gzipped or plain, must come out whole (padded in front, so a lost tail
  // would cut the JSON).
  for (const std::size_t size :
       {std::size_t{16383}, std::size_t{16384}, std::size_t{16385},
        std::size_t{(1U << 20U) + (1U << 14U)}, std::size_t{(1U << 20U) + (1U << 14U) + 1}}) {
    const std::string text = std::string(size - kClasses.size(), ' ') + kClasses;
    for (const auto& path :
         {write_gz("padded.json.gz", text), scratch_.write("padded.json", text)}) {
      const auto sut = read_raw_classes(path);
      ASSERT_TRUE(sut.ok()) << size << ": " << sut.error().message;
      EXPECT_EQ(sut->nodes.size(), 4U) << size;
    }
  }
}

TEST_F(RawReaderTest, ACutGzipFileIsAnIoErrorNotAShorterText) {
  // zlib ends a cut stream like a complete one (gzread returns 0); only gzerror tells. Cut in
  // the 8-byte trailer, the routine itself was all there and read as good (found by
  // fuzz_gz_file); cut in the data, the JSON scanner blamed the document.
  const auto whole = write_gz("whole.json.gz", good_routine());
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::size_t cut : {std::size_t{4}, std::size_t{8}, bytes.size() / 2}) {
    const auto path = scratch_.write("cut.json.gz", bytes.substr(0, bytes.size() - cut));
    const auto sut = read(path);
    ASSERT_FALSE(sut.ok()) << "cut " << cut;
    EXPECT_EQ(sut.error().code, ErrorCode::kIo) << "cut " << cut;
    EXPECT_THAT(sut.error().message, HasSubstr("cut.json.gz: read error"));
    EXPECT_THAT(sut.error().message, HasSubstr("unexpected end of file"));
  }
}

TEST_F(RawReaderTest, AGzipBombStopsAtTheInputLimit) {
  // 260 MiB of spaces compress to about 250 KB; reading stops once 256 MiB are out.
  const auto path = scratch_.path() / "routines_train" / "000.json.gz";
  std::filesystem::create_directories(path.parent_path());
  gzFile file = gzopen(path.c_str(), "wb1");
  ASSERT_NE(file, nullptr);
  const std::string chunk(1U << 20U, ' ');
  for (int i = 0; i < 260; ++i) gzwrite(file, chunk.data(), static_cast<unsigned>(chunk.size()));
  gzclose(file);
  ASSERT_LT(std::filesystem::file_size(path), kMaxInputBytes / 100);
  const auto sut = read(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_EQ(sut.error().code, ErrorCode::kIo);
  EXPECT_THAT(sut.error().message, HasSubstr("000.json.gz: decompresses to more than 268435456"));
}

TEST_F(RawReaderTest, ASymlinkToADeviceIsNotARoutine) {
  const auto path = scratch_.path() / "routines_train" / "000.json.gz";
  std::filesystem::create_directories(path.parent_path());
  std::filesystem::create_symlink("/dev/zero", path);
  const auto sut = read(path);
  ASSERT_FALSE(sut.ok());
  EXPECT_THAT(sut.error().message, HasSubstr("000.json.gz: not a regular file"));
}

}  // namespace
}  // namespace streak::scene
