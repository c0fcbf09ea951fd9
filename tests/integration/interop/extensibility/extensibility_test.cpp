// SPDX-License-Identifier: Apache-2.0
// Why every IDL type is @final (README, "Type evolution"; docs/interop.md), held against the
// tools of this machine: fastddsgen 2.3 writes the same code for an @appendable struct as for a
// @final one (Fast CDR 1.0 has XCDR1 only), while Cyclone's idlc makes the @appendable struct
// delimited (an XCDR2 DHEADER) and Cyclone refuses to write or read it as XCDR1, the only
// representation Fast DDS 2.9 has. Should a Debian update change either, this fails and the
// choice can be made again.
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>

#include <dds/dds.h>
#include <ext_appendable.h>
#include <ext_final.h>
#include <gtest/gtest.h>

namespace streak::testing {
namespace {

constexpr dds_domainid_t kDomain = 215;

// `text` with "x" for every `name` in it.
std::string with_x_for(const std::string& text, const std::string& name) {
  std::string out;
  std::size_t from = 0;
  for (auto at = text.find(name); at != std::string::npos; at = text.find(name, from)) {
    out.append(text, from, at - from).append("x");
    from = at + name.size();
  }
  return out.append(text, from, std::string::npos);
}

// A generated file without its comments (hashes, dates, the IDL's name), in lower case, with the
// struct's and the file's names replaced: what is left is the code.
std::string generated_code(const std::string& ext, const std::string& suffix) {
  const std::string file = "ext_" + ext + suffix;
  std::ifstream in(std::string(STREAK_EXT_FASTDDS_DIR) + "/fastdds_" + ext + "/" + file);
  EXPECT_TRUE(in.good()) << file;
  std::string code;
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    const std::string start = line.substr(first, 2);
    if (start == "//" || start == "/*" || start == "*/" || line[first] == '*') continue;
    for (char& c : line) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    code += line + '\n';
  }
  for (const std::string& name : {"ext" + ext + "sample", "ext_" + ext}) {
    code = with_x_for(code, name);
  }
  return code;
}

TEST(ExtensibilityTest, FastddsgenWritesTheSameCodeForAppendableAsForFinal) {
  for (const char* suffix : {".h", ".cxx", "PubSubTypes.h", "PubSubTypes.cxx"}) {
    SCOPED_TRACE(suffix);
    const std::string final_code = generated_code("final", suffix);
    ASSERT_FALSE(final_code.empty());
    EXPECT_EQ(generated_code("appendable", suffix), final_code);
  }
}

TEST(ExtensibilityTest, IdlcMakesAnAppendableStructDelimitedAndAFinalOneNot) {
  EXPECT_EQ(streak_test_msg_ExtAppendableSample_desc.m_ops[0], static_cast<uint32_t>(DDS_OP_DLC));
  EXPECT_NE(streak_test_msg_ExtFinalSample_desc.m_ops[0], static_cast<uint32_t>(DDS_OP_DLC));
}

class CycloneExtensibilityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = dds_create_domain(kDomain, "file://" STREAK_EXT_CYCLONE_CONFIG);
    ASSERT_GT(domain_, 0) << dds_strretcode(domain_);
    participant_ = dds_create_participant(kDomain, nullptr, nullptr);
    ASSERT_GT(participant_, 0) << dds_strretcode(participant_);
  }
  void TearDown() override {
    if (domain_ > 0) dds_delete(domain_);
  }
  // A writer (or reader) of `descriptor` that takes `representation` only.
  dds_entity_t endpoint(const dds_topic_descriptor_t& descriptor, const char* topic_name,
                        dds_data_representation_id_t representation, bool writer) {
    const dds_entity_t topic =
        dds_create_topic(participant_, &descriptor, topic_name, nullptr, nullptr);
    EXPECT_GT(topic, 0) << dds_strretcode(topic);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_data_representation(qos, 1, &representation);
    const dds_entity_t entity = writer ? dds_create_writer(participant_, topic, qos, nullptr)
                                       : dds_create_reader(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    return entity;
  }
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
};

TEST_F(CycloneExtensibilityTest, AnAppendableTypeIsRefusedAsXcdr1AndAFinalOneTaken) {
  for (const bool writer : {true, false}) {
    SCOPED_TRACE(writer ? "writer" : "reader");
    EXPECT_EQ(endpoint(streak_test_msg_ExtAppendableSample_desc, "appendable",
                       DDS_DATA_REPRESENTATION_XCDR1, writer),
              DDS_RETCODE_BAD_PARAMETER);
    EXPECT_GT(endpoint(streak_test_msg_ExtFinalSample_desc, "final", DDS_DATA_REPRESENTATION_XCDR1,
                       writer),
              0);
  }
}

TEST_F(CycloneExtensibilityTest, AnAppendableTypesWriterOffersXcdr2ByDefault) {
  const dds_entity_t topic = dds_create_topic(
      participant_, &streak_test_msg_ExtAppendableSample_desc, "appendable", nullptr, nullptr);
  ASSERT_GT(topic, 0);
  const dds_entity_t writer = dds_create_writer(participant_, topic, nullptr, nullptr);
  ASSERT_GT(writer, 0);
  dds_qos_t* qos = dds_create_qos();
  ASSERT_EQ(dds_get_qos(writer, qos), DDS_RETCODE_OK);
  uint32_t n = 0;
  dds_data_representation_id_t* values = nullptr;
  ASSERT_TRUE(dds_qget_data_representation(qos, &n, &values));
  ASSERT_EQ(n, 1U);
  EXPECT_EQ(values[0], DDS_DATA_REPRESENTATION_XCDR2);
  dds_free(values);
  dds_delete_qos(qos);
}

}  // namespace
}  // namespace streak::testing
