// scc/clone/ConfigurationKeys: which property keys name a group's offerer, and that a clone
// renames the offerer in the keys only, leaving values, comments and layout as written.
#include "scc/clone/ConfigurationKeys.h"

#include <gtest/gtest.h>

#include <map>

namespace scc::clone {
namespace {

// Renames the groups in `renames`; other groups stay.
auto renamer(std::map<std::string, std::string> renames) {
  return [renames = std::move(renames)](std::string_view group) -> std::optional<std::string> {
    auto it = renames.find(std::string(group));
    if (it == renames.end()) return std::nullopt;
    return it->second;
  };
}

TEST(ConfigurationKeys, OffererGroupOfKey) {
  EXPECT_EQ(offererGroupOfKey("ArmarX.WavingRemoteStateOfferer.KinematicUnitName"), "Waving");
  EXPECT_EQ(offererGroupOfKey("ArmarX.HandGroupRemoteStateOfferer"), "HandGroup");
  EXPECT_EQ(offererGroupOfKey("ArmarX.KinematicUnit.RobotFileName"), std::nullopt);
  // The offerer suffix alone names no group.
  EXPECT_EQ(offererGroupOfKey("ArmarX.RemoteStateOfferer.X"), std::nullopt);
  EXPECT_EQ(offererGroupOfKey("Ice.WavingRemoteStateOfferer.X"), std::nullopt);
  EXPECT_EQ(offererGroupOfKey("armarx.WavingRemoteStateOfferer.X"), std::nullopt);
  EXPECT_EQ(offererGroupOfKey(""), std::nullopt);
}

TEST(ConfigurationKeys, PropertyKeysSkipCommentsAndBlankLines) {
  std::string text =
      "# ArmarX.WavingRemoteStateOfferer.Commented = 1\n"
      "\n"
      "  ArmarX.A = 1\n"
      "! bang comment\n"
      "\tArmarX.B\t=  two = three\r\n"
      "NoValue\n"
      "   \n"
      "Last=x";
  std::vector<PropertyKey> keys = propertyKeys(text);
  ASSERT_EQ(keys.size(), 4U);
  EXPECT_EQ(keys[0].key, "ArmarX.A");
  EXPECT_EQ(text.substr(keys[0].offset, keys[0].key.size()), "ArmarX.A");
  EXPECT_EQ(keys[1].key, "ArmarX.B");
  EXPECT_EQ(text.substr(keys[1].offset, 8), "ArmarX.B");
  EXPECT_EQ(keys[2].key, "NoValue");
  EXPECT_EQ(keys[3].key, "Last");
}

TEST(ConfigurationKeys, RenamesOfferersInKeysOnly) {
  std::string text =
      "# the WavingRemoteStateOfferer talks to ArmarX.WavingRemoteStateOfferer.X\n"
      "ArmarX.WavingRemoteStateOfferer.KinematicUnitName = WavingRemoteStateOfferer\n"
      "  ArmarX.WavingRemoteStateOfferer.Speed=2\n"
      "ArmarX.HandGroupRemoteStateOfferer.HandUnitName = Armar3HandUnit\n"
      "ArmarX.OtherRemoteStateOfferer.X = 1\n"
      "ArmarX.KinematicUnit.Waving = yes";
  std::string expected =
      "# the WavingRemoteStateOfferer talks to ArmarX.WavingRemoteStateOfferer.X\n"
      "ArmarX.ICubWavingRemoteStateOfferer.KinematicUnitName = WavingRemoteStateOfferer\n"
      "  ArmarX.ICubWavingRemoteStateOfferer.Speed=2\n"
      "ArmarX.ICubHandGroupRemoteStateOfferer.HandUnitName = Armar3HandUnit\n"
      "ArmarX.OtherRemoteStateOfferer.X = 1\n"
      "ArmarX.KinematicUnit.Waving = yes";
  EXPECT_EQ(renameOfferersInKeys(
                text, renamer({{"Waving", "ICubWaving"}, {"HandGroup", "ICubHandGroup"}})),
            expected);
}

TEST(ConfigurationKeys, NothingToRenameKeepsTheTextByteForByte) {
  std::string text = "\n\tArmarX.WavingRemoteStateOfferer.A = 1 # trailing\n\n";
  EXPECT_EQ(renameOfferersInKeys(text, renamer({})), text);
  EXPECT_EQ(renameOfferersInKeys("", renamer({{"Waving", "X"}})), "");
}

TEST(ConfigurationKeys, TheRenamerIsAskedForEachOffererKey) {
  std::vector<std::string> asked;
  renameOfferersInKeys("ArmarX.ARemoteStateOfferer.x=1\nArmarX.B.y=2\nArmarX.CRemoteStateOfferer=3",
                       [&](std::string_view g) -> std::optional<std::string> {
                         asked.emplace_back(g);
                         return std::nullopt;
                       });
  EXPECT_EQ(asked, (std::vector<std::string>{"A", "C"}));
}

}  // namespace
}  // namespace scc::clone
