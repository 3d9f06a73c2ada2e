// The profile tree under the implicit Root: building it, merging definitions from several
// profiles files, conflicts, lineage (the order defaults are looked up in) and reading the
// samples' profiles files.
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"
#include "scc/model/ProfileTree.h"
#include "scc/support/Files.h"

namespace scc::model {
namespace {

using Names = std::vector<std::string>;

SourceLoc at(std::uint32_t line) {
  return SourceLoc{0, line, 1, 0};
}

TEST(ProfileTree, StartsWithRootOnly) {
  ProfileTree tree;
  EXPECT_EQ(tree.root().name, "Root");
  EXPECT_EQ(tree.root().parent, nullptr);
  EXPECT_FALSE(tree.root().loc.valid());
  EXPECT_EQ(tree.names(), Names{"Root"});
  EXPECT_EQ(tree.find("Root"), &tree.root());
  EXPECT_EQ(tree.lineage("Root"), Names{"Root"});
}

TEST(ProfileTree, NestedProfilesAndLineage) {
  ProfileTree tree;
  const Profile* teo = tree.add("Root", "TEO", at(3));
  const Profile* sim = tree.add("TEO", "TEOSimulation", at(5));
  tree.add("TEO", "TEOReal", at(6));
  tree.add("Root", "Armar3", at(9));
  ASSERT_NE(teo, nullptr);
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->parent, teo);
  EXPECT_EQ(teo->parent, &tree.root());
  EXPECT_EQ(sim->loc.line, 5U);
  EXPECT_EQ(tree.find("TEOSimulation"), sim);
  // The nearest profile first, Root last: the order defaults are looked up in.
  EXPECT_EQ(tree.lineage("TEOSimulation"), (Names{"TEOSimulation", "TEO", "Root"}));
  EXPECT_EQ(tree.lineage("Armar3"), (Names{"Armar3", "Root"}));
  // Depth first, children in the order they were defined.
  EXPECT_EQ(tree.names(), (Names{"Root", "TEO", "TEOSimulation", "TEOReal", "Armar3"}));
}

TEST(ProfileTree, UnknownProfiles) {
  ProfileTree tree;
  EXPECT_EQ(tree.find("Nope"), nullptr);
  EXPECT_TRUE(tree.lineage("Nope").empty());
  EXPECT_EQ(tree.find(""), nullptr);
}

TEST(ProfileTree, TheSameProfileUnderTheSameParentMerges) {
  // Two packages both define TEO > TEOSimulation (as TEOWaving and WavingReDo do).
  ProfileTree tree;
  const Profile* conflict = reinterpret_cast<const Profile*>(1);
  const Profile* first = tree.add("Root", "TEO", at(3), &conflict);
  EXPECT_EQ(conflict, nullptr);
  tree.addPackage("TEO", "TEOWaving");
  const Profile* second = tree.add("Root", "TEO", at(30), &conflict);
  EXPECT_EQ(conflict, nullptr);
  tree.addPackage("TEO", "WavingReDo");
  EXPECT_EQ(first, second);
  EXPECT_EQ(second->loc.line, 3U) << "the location stays where it was first defined";
  EXPECT_EQ(second->packages, (Names{"TEOWaving", "WavingReDo"}));
  EXPECT_EQ(tree.names(), (Names{"Root", "TEO"}));
}

TEST(ProfileTree, TheSameProfileUnderAnotherParentIsAConflict) {
  ProfileTree tree;
  tree.add("Root", "A", at(1));
  tree.add("Root", "B", at(2));
  const Profile* sim = tree.add("A", "Sim", at(3));
  const Profile* conflict = nullptr;
  const Profile* again = tree.add("B", "Sim", at(4), &conflict);
  EXPECT_EQ(conflict, sim);
  EXPECT_EQ(again, sim);
  // Nothing changed: Sim stays under A.
  EXPECT_EQ(tree.lineage("Sim"), (Names{"Sim", "A", "Root"}));
  EXPECT_TRUE(tree.find("B")->children.empty());
}

TEST(ProfileTree, AProfileCannotBeMadeItsOwnChild) {
  ProfileTree tree;
  tree.add("Root", "A", at(1));
  const Profile* conflict = nullptr;
  tree.add("A", "A", at(2), &conflict);
  EXPECT_NE(conflict, nullptr);
  EXPECT_EQ(tree.lineage("A"), (Names{"A", "Root"}));
}

TEST(ProfileTree, RootCannotBeRedefined) {
  ProfileTree tree;
  tree.add("Root", "A", at(1));
  const Profile* conflict = nullptr;
  EXPECT_EQ(tree.add("A", "Root", at(2), &conflict), &tree.root());
  EXPECT_EQ(tree.root().parent, nullptr);
  EXPECT_EQ(tree.lineage("A"), (Names{"A", "Root"}));
}

TEST(ProfileTree, PackagesOfAnUnknownProfileAreIgnored) {
  ProfileTree tree;
  tree.addPackage("Nope", "X");
  EXPECT_TRUE(tree.root().packages.empty());
}

TEST(ProfileTree, PointersStayValidWhenTheTreeGrowsAndMoves) {
  ProfileTree tree;
  const Profile* first = tree.add("Root", "P0", at(1));
  for (int i = 1; i < 500; ++i)
    tree.add("P" + std::to_string(i - 1), "P" + std::to_string(i), at(1));
  EXPECT_EQ(tree.find("P0"), first);
  ProfileTree moved = std::move(tree);
  EXPECT_EQ(moved.find("P0"), first);
  EXPECT_EQ(moved.lineage("P499").size(), 501U);
  EXPECT_EQ(moved.find("P499")->parent, moved.find("P498"));
}

// ---------------------------------------------------------------------------------------------
// The samples' profiles files, read through scc/io.

#ifdef SCC_SAMPLES_DIR
TEST(ProfileTree, BothSampleProfileFilesMergeIntoOneTree) {
  test::Harness h;
  ProfileTree tree;
  for (const char* pkg : {"TEOWaving", "WavingReDo"}) {
    std::filesystem::path p = std::filesystem::path(SCC_SAMPLES_DIR) /
                              "AlvaroMartinezR/teo-armarx-packages" / pkg / "data" / pkg /
                              ("StatechartProfiles-" + std::string(pkg) + ".xml");
    std::string error;
    auto text = readFile(p, error);
    ASSERT_TRUE(text) << p << ": " << error;
    EXPECT_TRUE(io::readProfiles(h.add(p.string(), *text), h.sources, h.diags, tree));
  }
  EXPECT_TRUE(h.list().empty()) << ::testing::PrintToString(h.list());
  EXPECT_EQ(tree.names(), (Names{"Root", "TEO", "TEOSimulation", "TEOReal"}));
  EXPECT_EQ(tree.find("TEO")->packages, (Names{"TEOWaving", "WavingReDo"}));
  EXPECT_EQ(tree.lineage("TEOReal"), (Names{"TEOReal", "TEO", "Root"}));
  const Profile* sim = tree.find("TEOSimulation");
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->loc.line, 5U);
  EXPECT_EQ(sim->loc.column, 17U);  // the sample indents with spaces
}
#endif

TEST(ProfileTree, AConflictBetweenFilesIsReportedWithBothPlaces) {
  test::Harness h;
  ProfileTree tree;
  FileId a =
      h.add("a/StatechartProfiles-A.xml",
            "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<Profiles>\n\t<Profile name=\"X\">\n"
            "\t\t<Profile name=\"Sim\"/>\n\t</Profile>\n</Profiles>\n");
  FileId b = h.add("b/StatechartProfiles-B.xml",
                   "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<Profiles>\n\t<Profile "
                   "name=\"Sim\"/>\n</Profiles>\n");
  EXPECT_TRUE(io::readProfiles(a, h.sources, h.diags, tree));
  io::readProfiles(b, h.sources, h.diags, tree);
  ASSERT_EQ(
      h.list(),
      (Names{"3:2 SCC1601 profile 'Sim' is defined under 'Root' here but under 'X' elsewhere"}));
  const Diagnostic& d = h.diags.all().front();
  EXPECT_EQ(d.loc.file, b);
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_EQ(d.notes[0].loc.file, a);
  EXPECT_EQ(d.notes[0].loc.line, 4U);
  EXPECT_EQ(d.notes[0].message, "first defined here");
}

TEST(ProfileTree, WritesInTheEditorsStyle) {
  ProfileTree tree;
  tree.add("Root", "TEO", {});
  tree.addPackage("TEO", "TEOWaving");
  tree.add("TEO", "TEOSimulation", {});
  tree.add("Root", "Armar3", {});
  EXPECT_EQ(io::writeProfiles(tree),
            "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
            "<Profiles>\n"
            "\t<Profile name=\"TEO\">\n"
            "\t\t<Package name=\"TEOWaving\"/>\n"
            "\t\t<Profile name=\"TEOSimulation\"/>\n"
            "\t</Profile>\n"
            "\t<Profile name=\"Armar3\"/>\n"
            "</Profiles>\n"
            "\n");
}

}  // namespace
}  // namespace scc::model
