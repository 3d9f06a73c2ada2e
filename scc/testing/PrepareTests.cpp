#include "scc/testing/PrepareTests.h"

#include <filesystem>
#include <map>

#include "scc/resolve/Workspace.h"
#include "scc/support/Files.h"
#include "scc/support/Text.h"
#include "scc/testing/TestChecks.h"

namespace scc::testing {
namespace fs = std::filesystem;

namespace {

// A path written in the test file, as scc run gets it: relative ones are relative to the test
// file's folder. One that starts with '-' would be read as an option.
std::string fromTestFile(const fs::path& dir, const std::string& written) {
  fs::path p(written);
  std::string out =
      p.is_absolute() ? p.lexically_normal().string() : (dir / p).lexically_normal().string();
  return startsWith(out, "-") ? "./" + out : out;
}

// A group attribute names a file when it looks like a path; otherwise it is a group's name.
bool namesGroupFile(const std::string& group) {
  return endsWith(group, ".scgxml") || group.find('/') != std::string::npos;
}

class FilePreparer {
 public:
  FilePreparer(const model::StatechartTestFile& file, std::size_t fileIndex,
               const PrepareOptions& options, SourceManager& sources, DiagnosticEngine& diags)
      : file_(file),
        fileIndex_(fileIndex),
        options_(options),
        sources_(sources),
        diags_(diags),
        dir_(fs::path(sources.path(file.file)).parent_path()),
        ws_(sources, diags) {
    if (dir_.empty()) dir_ = ".";
  }

  std::vector<TestCase> prepare() {
    loadWorkspace();
    std::vector<TestCase> out;
    for (const model::StatechartTest& t : file_.tests) {
      if (auto c = prepare(t)) out.push_back(std::move(*c));
    }
    return out;
  }

 private:
  // One workspace for the file: its tests' package paths together.
  void loadWorkspace() {
    resolve::PackagePathOptions paths = options_.paths;
    for (const model::TestPackagePath& p : file_.packagePath) {
      std::string dir = fromTestFile(dir_, p.dir);
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) {
        diags_.report(Rule::TestFileMissing, sources_.attributeLoc(p.loc, "dir"),
                      "package path folder '" + dir + "' does not exist");
        continue;
      }
      filePackagePath_.push_back(dir);
      paths.packagePath.push_back(dir);
    }
    std::vector<fs::path> groupRoots;
    for (const model::StatechartTest& t : file_.tests) {
      if (t.skip || !namesGroupFile(t.group)) continue;
      std::string groupFile = fromTestFile(dir_, t.group);
      std::error_code ec;
      if (fs::is_regular_file(groupFile, ec))
        groupRoots.push_back(resolve::packageRootOf(groupFile));
    }
    resolve::addPackagePath(ws_, paths, groupRoots);
    ws_.load();
  }

  const model::Group* findGroup(const model::StatechartTest& t, std::string& groupFile) {
    SourceLoc at = sources_.attributeLoc(t.loc, "group");
    if (namesGroupFile(t.group)) {
      groupFile = fromTestFile(dir_, t.group);
      std::error_code ec;
      if (!fs::is_regular_file(groupFile, ec)) {
        diags_.report(Rule::TestGroupUnknown, at, "group file '" + groupFile + "' does not exist");
        return nullptr;
      }
      auto found = ws_.groupsUnder(groupFile);
      if (found.empty()) {
        diags_.report(Rule::TestGroupUnknown, at,
                      "'" + groupFile + "' holds no group that could be read");
        return nullptr;
      }
      return found.front();
    }
    const model::Group* g = ws_.findGroup(t.group);
    if (g == nullptr) {
      std::vector<std::string> names, roots;
      for (const auto& group : ws_.groups())
        names.push_back(group->name);
      for (const fs::path& r : ws_.searchRoots())
        roots.push_back(r.string());
      diags_
          .report(Rule::TestGroupUnknown, at,
                  "no group '" + t.group + "' on the package path" + didYouMean(t.group, names))
          .note("the package path: " + join(roots, ", "));
      return nullptr;
    }
    groupFile = g->file.string();
    return g;
  }

  const model::State* findState(const model::StatechartTest& t, const model::Group& g) {
    const model::StateEntry* entry = g.findStateByName(t.state);
    if (entry != nullptr) return entry->state.get();  // null: its file's errors are reported
    std::vector<std::string> states;
    for (const model::StateEntry& e : g.states) {
      if (e.state) states.push_back(e.state->name);
    }
    diags_
        .report(
            Rule::TestStateUnknown, sources_.attributeLoc(t.loc, "state"),
            "group '" + g.name + "' has no state '" + t.state + "'" + didYouMean(t.state, states))
        .note(states.empty() ? "it has no states" : "its states are " + quotedList(states));
    return nullptr;
  }

  // The scene, robot or scenario file; empty if it does not exist (reported).
  std::string simFile(const model::StatechartTest& t, const char* attr,
                      const std::optional<std::string>& written) {
    if (!written) return {};
    std::string path = fromTestFile(dir_, *written);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      diags_.report(Rule::TestFileMissing, sources_.attributeLoc(t.loc, attr),
                    std::string(attr) + " file '" + path + "' does not exist");
      return {};
    }
    return path;
  }

  std::optional<TestCase> prepare(const model::StatechartTest& t) {
    TestCase c;
    c.name = t.name;
    c.state = t.state;
    c.file = sources_.path(file_.file);
    c.fileIndex = fileIndex_;
    c.loc = t.loc;
    c.timeoutMs = t.timeoutMs.value_or(options_.defaultTimeoutMs);
    if (t.skip) {
      // Not checked: a skipped test may name what does not exist yet.
      c.skip = *t.skip;
      c.group = namesGroupFile(t.group) ? fs::path(t.group).stem().string() : t.group;
      return c;
    }
    std::size_t errors = diags_.errorCount();
    std::string groupFile;
    const model::Group* group = findGroup(t, groupFile);
    const model::State* state = group != nullptr ? findState(t, *group) : nullptr;
    if (t.profile && ws_.profiles().find(*t.profile) == nullptr) {
      diags_.report(Rule::ProfileUnknown, sources_.attributeLoc(t.loc, "profile"),
                    "profile '" + *t.profile +
                        "' is not defined by any profiles file on the "
                        "package path of the test");
    }
    std::string scene = simFile(t, "scene", t.scene);
    std::string robot = simFile(t, "robot", t.robot);
    std::string scenario = simFile(t, "scenario", t.scenario);
    bool sim = t.scene || t.robot || t.scenario;
    if (state != nullptr) {
      StateUnderTest under{ws_, *group, *state, t.singleProcess || sim, sim};
      checkTest(t, under, diags_, c.expect);
    }
    if (state == nullptr || diags_.errorCount() != errors) return std::nullopt;

    c.group = group->name;
    // Every value as --option=value: a value that starts with '-' is then not an option.
    std::vector<std::string>& a = c.runArguments;
    auto option = [&](const char* name, const std::string& value) {
      a.push_back(std::string(name) + "=" + value);
    };
    a.push_back("run");
    for (const std::string& p : options_.paths.packagePath)
      option("--package-path", p);
    for (const std::string& p : filePackagePath_)
      option("--package-path", p);
    if (options_.paths.noDefaultPackagePath) a.push_back("--no-default-package-path");
    for (const std::string& p : options_.pluginPaths)
      option("--plugin-path", p);
    if (t.profile) option("--profile", *t.profile);
    if (t.singleProcess) a.push_back("--single-process");
    if (!scene.empty()) option("--scene", scene);
    if (!robot.empty()) option("--robot", robot);
    if (!scenario.empty()) option("--scenario", scenario);
    // A test wants its answer soon: the simulation runs as fast as it can unless told.
    if (sim) option("--sim-speed", t.simSpeed.value_or("max"));
    for (const model::TestInput& in : t.inputs)
      option("--input", in.name + "=" + in.value);
    a.push_back(startsWith(groupFile, "-") ? "./" + groupFile : groupFile);
    a.push_back(t.state);
    return c;
  }

  const model::StatechartTestFile& file_;
  std::size_t fileIndex_;
  const PrepareOptions& options_;
  SourceManager& sources_;
  DiagnosticEngine& diags_;
  fs::path dir_;
  resolve::Workspace ws_;
  std::vector<std::string> filePackagePath_;
};

}  // namespace

std::vector<TestCase> prepareTests(const model::StatechartTestFile& file, std::size_t fileIndex,
                                   const PrepareOptions& options, SourceManager& sources,
                                   DiagnosticEngine& diags) {
  return FilePreparer(file, fileIndex, options, sources, diags).prepare();
}

void reportDuplicateNames(const std::vector<TestCase>& tests, DiagnosticEngine& diags) {
  std::map<std::pair<std::string, std::string>, const TestCase*> seen;
  for (const TestCase& t : tests) {
    auto [it, first] = seen.emplace(std::make_pair(t.group, t.name), &t);
    if (first) continue;
    const SourceManager& sources = diags.sources();
    diags
        .report(Rule::TestDuplicate, sources.attributeLoc(t.loc, "name"),
                "a second test '" + t.name + "' of group '" + t.group +
                    "'; test names are unique within a group")
        .note(sources.attributeLoc(it->second->loc, "name"), "the first is here");
  }
}

}  // namespace scc::testing
