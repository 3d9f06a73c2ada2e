// scc/tooling/RenameRules: which names of a group's user code change in its clone, decided on
// names alone (the Clang part that finds the names is tested by tests/cli/clone).
#include "scc/tooling/RenameRules.h"

#include <gtest/gtest.h>

namespace scc::tooling {
namespace {

RenameRules figure8() {
  return RenameRules(
      {{"HandGroup", "ICubHandGroup"}, {"MotionControlGroup", "ICubMotionControlGroup"}},
      {{"HandGroupRemoteStateOfferer.h", "ICubHandGroupRemoteStateOfferer.h"},
       {"CloseHand.h", "CloseHand.h"}});
}

TEST(RenameRules, NamespaceIsExactlyAGroupName) {
  RenameRules r = figure8();
  EXPECT_EQ(r.namespaceName("HandGroup"), "ICubHandGroup");
  EXPECT_EQ(r.namespaceName("MotionControlGroup"), "ICubMotionControlGroup");
  EXPECT_EQ(r.namespaceName("HandGroupX"), std::nullopt);
  EXPECT_EQ(r.namespaceName("handgroup"), std::nullopt);
  EXPECT_EQ(r.namespaceName(""), std::nullopt);
}

TEST(RenameRules, PrefixedNameNeedsAnUpperCaseLetterOrUnderscoreAfterTheGroup) {
  RenameRules r = figure8();
  EXPECT_EQ(r.prefixedName("HandGroupRemoteStateOfferer"), "ICubHandGroupRemoteStateOfferer");
  EXPECT_EQ(r.prefixedName("MotionControlGroup_Helper"), "ICubMotionControlGroup_Helper");
  EXPECT_EQ(r.prefixedName("HandGroupie"), std::nullopt);
  EXPECT_EQ(r.prefixedName("HandGroup"), std::nullopt);  // the name itself: namespaceName's
  EXPECT_EQ(r.prefixedName("MyHandGroupOfferer"), std::nullopt);
}

TEST(RenameRules, TheLongestMatchingGroupNameWins) {
  // Groups Hand and HandGroup: HandGroupX begins with both names.
  RenameRules r({{"Hand", "ICubHand"}, {"HandGroup", "ICubHandGroup"}}, {});
  EXPECT_EQ(r.prefixedName("HandGroupX"), "ICubHandGroupX");
  EXPECT_EQ(r.prefixedName("HandUnit"), "ICubHandUnit");
  EXPECT_EQ(r.prefixedName("Handle"), std::nullopt);
}

TEST(RenameRules, IncludePathRenamesGroupFoldersAndRenamedFiles) {
  RenameRules r = figure8();
  EXPECT_EQ(r.includePath("HandGroup/HandGroupRemoteStateOfferer.h"),
            "ICubHandGroup/ICubHandGroupRemoteStateOfferer.h");
  EXPECT_EQ(r.includePath("HandGroupRemoteStateOfferer.h"), "ICubHandGroupRemoteStateOfferer.h");
  EXPECT_EQ(r.includePath("RobotSkills/statecharts/HandGroup/CloseHand.h"),
            "RobotSkills/statecharts/ICubHandGroup/CloseHand.h");
  // A state's file keeps its name; a folder that is no group and an unknown file stay.
  EXPECT_EQ(r.includePath("CloseHand.h"), std::nullopt);
  EXPECT_EQ(r.includePath("Other/CloseHand.h"), std::nullopt);
  EXPECT_EQ(r.includePath("HandGroup.h"), std::nullopt);
  EXPECT_EQ(r.includePath("vector"), std::nullopt);
  // Only a folder named exactly after a group, not the last part.
  EXPECT_EQ(r.includePath("x/HandGroup"), std::nullopt);
}

TEST(RenameRules, StringLiteralIsExactlyAGroupOrItsOfferer) {
  RenameRules r = figure8();
  EXPECT_EQ(r.stringLiteral("HandGroup"), "ICubHandGroup");
  EXPECT_EQ(r.stringLiteral("HandGroupRemoteStateOfferer"), "ICubHandGroupRemoteStateOfferer");
  EXPECT_EQ(r.stringLiteral("MotionControlGroupRemoteStateOfferer"),
            "ICubMotionControlGroupRemoteStateOfferer");
  EXPECT_EQ(r.stringLiteral("the HandGroup"), std::nullopt);
  EXPECT_EQ(r.stringLiteral("HandGroup opened"), std::nullopt);
  EXPECT_EQ(r.stringLiteral("RemoteStateOfferer"), std::nullopt);
  EXPECT_EQ(r.stringLiteral("OtherGroupRemoteStateOfferer"), std::nullopt);
  EXPECT_EQ(r.stringLiteral(""), std::nullopt);
}

TEST(RenameRules, NoRenamesChangeNothing) {
  RenameRules r({}, {});
  EXPECT_EQ(r.namespaceName("HandGroup"), std::nullopt);
  EXPECT_EQ(r.prefixedName("HandGroupRemoteStateOfferer"), std::nullopt);
  EXPECT_EQ(r.includePath("HandGroup/X.h"), std::nullopt);
  EXPECT_EQ(r.stringLiteral("HandGroup"), std::nullopt);
}

}  // namespace
}  // namespace scc::tooling
