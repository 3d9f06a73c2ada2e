// Reading then writing any state or group file the ArmarX editor wrote yields identical bytes.
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"
#include "scc/support/Files.h"

namespace scc {
namespace {

class SampleRoundTrip : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(SampleRoundTrip, WritesIdenticalBytes) {
  test::Harness h;
  std::string error;
  auto text = readFile(GetParam(), error);
  ASSERT_TRUE(text) << error;
  FileId file = h.add(GetParam().string(), *text);
  std::string written;
  if (GetParam().extension() == ".scgxml") {
    auto group = io::readGroup(file, h.sources, h.diags);
    ASSERT_TRUE(group) << ::testing::PrintToString(h.list());
    written = io::writeGroup(*group);
  } else {
    auto state = io::readState(file, h.sources, h.diags);
    ASSERT_TRUE(state) << ::testing::PrintToString(h.list());
    written = io::writeState(*state);
  }
  EXPECT_TRUE(h.list().empty()) << ::testing::PrintToString(h.list());
  EXPECT_EQ(written, *text);
}

std::string testName(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string rel = info.param.lexically_relative(SCC_SAMPLES_DIR).string();
  std::string name;
  for (char c : rel)
    name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(ArmarXSamples, SampleRoundTrip,
                         ::testing::ValuesIn(test::sampleStatechartFiles()), testName);

TEST(SampleRoundTrip, CoversEverySample) {
  // 5 groups and 14 state files are in the samples (MANIFEST.txt); none may be skipped.
  auto files = test::sampleStatechartFiles();
  EXPECT_EQ(
      std::count_if(files.begin(), files.end(), [](auto& p) { return p.extension() == ".scgxml"; }),
      5);
  EXPECT_EQ(
      std::count_if(files.begin(), files.end(), [](auto& p) { return p.extension() == ".xml"; }),
      14);
}

}  // namespace
}  // namespace scc
