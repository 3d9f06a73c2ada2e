// libFuzzer target over profiles files (data/<Package>/StatechartProfiles-<Package>.xml): the
// whole input is the file. Whatever it holds, the profile tree stays a tree under Root (every
// profile's lineage ends at Root without repeating a name, parents and children agree), reading
// the same file a second time (two packages naming the same profiles) changes no lineage, and a
// file read without errors is written back by scc format's writer to one that reads again,
// without errors, to the same tree.
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "FuzzChecks.h"
#include "FuzzDiagnostics.h"
#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"
#include "scc/model/ProfileTree.h"

namespace {

using scc::fuzz::violated;

void checkTree(const scc::model::ProfileTree& tree, std::string_view input) {
  std::vector<std::string> names = tree.names();
  if (names.empty() || names.front() != scc::model::ProfileTree::kRoot)
    violated("the profile names do not start with Root", input);
  std::set<std::string> unique(names.begin(), names.end());
  if (unique.size() != names.size()) violated("a profile is named twice in the tree", input);
  for (const std::string& name : names) {
    const scc::model::Profile* p = tree.find(name);
    if (p == nullptr) violated("a profile in names() is not found", name);
    std::vector<std::string> lineage = tree.lineage(name);
    if (lineage.empty() || lineage.front() != name ||
        lineage.back() != scc::model::ProfileTree::kRoot)
      violated("a lineage does not run from the profile to Root", name);
    if (std::set<std::string>(lineage.begin(), lineage.end()).size() != lineage.size())
      violated("a lineage repeats a profile", name);
    for (const scc::model::Profile* c : p->children) {
      if (c->parent != p) violated("a child's parent is another profile", name + " / " + c->name);
    }
    if (p->parent != nullptr) {
      const auto& siblings = p->parent->children;
      if (std::find(siblings.begin(), siblings.end(), p) == siblings.end())
        violated("a profile is not among its parent's children", name);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(bytes), size);
  scc::SourceManager sources;
  scc::DiagnosticEngine diags(sources);
  scc::FileId file =
      sources.addFile("/scc-fuzz/P/data/P/StatechartProfiles-P.xml", std::string(text));
  scc::model::ProfileTree tree;
  bool read = scc::io::readProfiles(file, sources, diags, tree);
  scc::fuzz::checkLocations(diags);
  scc::fuzz::printAll(diags, false);
  checkTree(tree, text);
  if (!read) return 0;
  bool clean = !diags.hasErrors();

  // A second package with the same profiles file.
  std::vector<std::vector<std::string>> lineages;
  for (const std::string& name : tree.names())
    lineages.push_back(tree.lineage(name));
  scc::FileId second =
      sources.addFile("/scc-fuzz/Q/data/Q/StatechartProfiles-Q.xml", std::string(text));
  (void)scc::io::readProfiles(second, sources, diags, tree);
  checkTree(tree, text);
  std::vector<std::string> names = tree.names();
  if (names.size() != lineages.size())
    violated("reading a profiles file twice added profiles", text);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (tree.lineage(names[i]) != lineages[i])
      violated("reading a profiles file twice moved a profile", text);
  }
  if (!clean) return 0;

  scc::model::ProfileTree once;
  scc::DiagnosticEngine onceDiags(sources);
  (void)scc::io::readProfiles(file, sources, onceDiags, once);
  std::string written = scc::io::writeProfiles(once);
  scc::SourceManager sources2;
  scc::DiagnosticEngine diags2(sources2);
  scc::FileId again = sources2.addFile("StatechartProfiles-P.xml", written);
  scc::model::ProfileTree back;
  if (!scc::io::readProfiles(again, sources2, diags2, back) || diags2.hasErrors())
    violated("a profiles file as written does not read back",
             std::string(text) + "\nwritten as\n" + written);
  if (back.names() != once.names())
    violated("a profiles file as written has other profiles", written);
  for (const std::string& name : once.names()) {
    if (back.lineage(name) != once.lineage(name))
      violated("a profiles file as written moves a profile", name + "\n" + written);
    if (back.find(name)->packages != once.find(name)->packages)
      violated("a profiles file as written has other packages", name + "\n" + written);
  }
  return 0;
}
