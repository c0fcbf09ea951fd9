// SPDX-License-Identifier: Apache-2.0
// Runtime dispatch of streak_model (common/model/CMakeLists.txt): the dynamic loader runs the
// copy for the best x86-64 level this CPU has, each copy runs when it is the one chosen, and all
// copies compute the same loss and gradient up to float rounding. The probe is run through
// ld.so, whose --glibc-hwcaps-mask limits the levels it may pick, so every copy this CPU can
// run is exercised; its "--help" says which levels the CPU supports.
#include <array>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

constexpr const char* kLoader = "/lib64/ld-linux-x86-64.so.2";

std::string output_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string text;
  std::array<char, 256> chunk{};
  while (fgets(chunk.data(), static_cast<int>(chunk.size()), pipe.get()) != nullptr) {
    text += chunk.data();
  }
  return text;
}

std::vector<std::string> built_levels() {  // STREAK_DISPATCH_LEVELS (comma-separated), best last
  std::vector<std::string> levels;
  std::stringstream list(STREAK_DISPATCH_LEVELS);
  for (std::string level; std::getline(list, level, ',');) {
    if (!level.empty()) levels.push_back(level);
  }
  return levels;
}

bool cpu_supports(const std::string& level) {
  return output_of(std::string(kLoader) + " --help").find(level + " (supported") !=
         std::string::npos;
}

struct ProbeResult {
  std::string isa;
  double loss = 0;
  double gradient_norm = 0;
};

ProbeResult probe(const std::string& hwcaps_mask) {
  std::string command = std::string(kLoader) + " ";
  if (!hwcaps_mask.empty()) command += "--glibc-hwcaps-mask " + hwcaps_mask + " ";
  std::istringstream line(output_of(command + STREAK_KERNEL_ISA_PROBE));
  ProbeResult result;
  line >> result.isa >> result.loss >> result.gradient_norm;
  return result;
}

class KernelDispatch : public ::testing::Test {
 protected:
  void SetUp() override {
    if (built_levels().empty()) GTEST_SKIP() << "built without runtime dispatch (STREAK_ARCH set)";
  }
};

TEST_F(KernelDispatch, LoaderRunsTheBestCopyTheCpuSupports) {
  std::string expected = "default";
  for (const auto& level : built_levels()) {
    if (cpu_supports(level)) expected = level;
  }
  EXPECT_EQ(probe("").isa, expected);
}

TEST_F(KernelDispatch, EveryCopyRunsAndComputesTheSameMath) {
  const ProbeResult portable = probe("none");
  ASSERT_EQ(portable.isa, "default");
  ASSERT_GT(portable.loss, 0.0);
  int checked = 0;
  for (const auto& level : built_levels()) {
    if (!cpu_supports(level)) continue;
    const ProbeResult copy = probe(level);
    EXPECT_EQ(copy.isa, level);
    EXPECT_NEAR(copy.loss, portable.loss, 1e-5 * portable.loss) << level;
    EXPECT_NEAR(copy.gradient_norm, portable.gradient_norm, 1e-4 * portable.gradient_norm) << level;
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "this CPU supports none of " << STREAK_DISPATCH_LEVELS;
}

}  // namespace
