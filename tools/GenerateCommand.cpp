// scc generate: typed C++ wrappers, user-code skeletons and the plugin entry of groups.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "scc/check/Validator.h"
#include "scc/gen/GeneratedOutput.h"
#include "scc/gen/GroupGenerator.h"
#include "scc/support/OutputFolder.h"
#include "scc/support/ParallelFor.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;

namespace {

// A skeleton written is the user's file from now on: say where it is.
void writeInside(const resolve::Workspace& ws, const OutputFolder& folder,
                 const gen::GeneratedFile& file, bool skeleton, gen::WriteCounts& counts) {
  if (gen::writeGenerated(ws, folder, file, skeleton, counts) == gen::Written::Written && skeleton)
    std::cerr << "scc generate: wrote skeleton " << (folder.root() / file.path).string() << '\n';
}

}  // namespace

int runGenerate(const GenerateOptions& options) {
  Session session(options.diagnostics);
  // The generated code of a group does not depend on the groups its RemoteStates name, so an
  // unresolved one is no reason to stop (it still stops scc run).
  session.diags.overrideSeverity(Rule::RemoteGroupUnresolved, Severity::Warning);
  if (options.skeletons && options.groupFiles.size() != 1) {
    std::cerr << "scc generate: --skeletons takes exactly one GROUPFILE\n";
    return kExitUsage;
  }
  std::vector<fs::path> roots;
  for (const std::string& f : options.groupFiles) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) {
      std::cerr << "scc generate: '" << f << "' is not a group file\n";
      return kExitUsage;
    }
    roots.push_back(resolve::packageRootOf(f));
  }
  session.setUpPackagePath(options.paths, roots);
  session.workspace.load();
  std::vector<const model::Group*> groups;
  std::map<fs::path, const model::Group*> byFile;  // one canonical path per group, not per argument
  for (const auto& g : session.workspace.groups())
    byFile.emplace(fs::weakly_canonical(g->file), g.get());
  for (const std::string& f : options.groupFiles) {
    auto it = byFile.find(fs::weakly_canonical(f));
    if (it == byFile.end()) return session.finish() == kExitOk ? kExitUsage : kExitDiagnostics;
    groups.push_back(it->second);
  }
  // Only what the generated code depends on: scc validate (and scc run) check the rest.
  check::ValidateOptions checks;
  checks.generatedCodeOnly = true;
  check::validate(session.workspace, groups, checks);
  if (session.diags.hasErrors()) return session.finish();

  if (options.listInputs) {
    for (const model::Group* g : groups) {
      for (const fs::path& p : gen::generationInputs(session.workspace, *g))
        std::cout << p.string() << '\n';
    }
    return session.finish();
  }

  fs::path templatesDir =
      options.templates ? fs::path(*options.templates) : gen::defaultTemplatesDir();
  auto templates = gen::TemplateSet::load(templatesDir, session.sources, session.diags);
  if (!templates) return session.finish();

  fs::path outDir = options.outDir;
  const OutputFolder output(outDir);
  std::optional<OutputFolder> skeletonFolder;
  if (options.skeletons) skeletonFolder.emplace(*options.skeletons);
  gen::WriteCounts counts;
  auto generate = [&](const model::Group& g, const gen::TemplateSet& set) {
    fs::path userCode = options.skeletons
                            ? fs::path(*options.skeletons)
                            : (options.userCode ? fs::path(*options.userCode) : g.dir);
    if (skeletonFolder && !options.listOutputs) {
      for (const gen::GeneratedFile& f : gen::skeletonFiles(g, set))
        writeInside(session.workspace, *skeletonFolder, f, true, counts);
    }
    auto files = gen::generateGroup(session.workspace, g, userCode, set, session.diags);
    if (!files) return;
    for (const gen::GeneratedFile& f : *files) {
      if (options.listOutputs) {
        std::cout << (outDir / f.path).string() << '\n';
      } else {
        writeInside(session.workspace, output, f, false, counts);
      }
    }
  };
  // Groups are independent: rendered and written on every core (kainjow's templates are not
  // documented as thread-safe, so each thread renders with its own copy). Diagnostics are
  // sorted when printed, so the output does not depend on the order.
  unsigned threads = options.listOutputs ? 1U
                                         : std::min<unsigned>(defaultThreads(),
                                                              static_cast<unsigned>(groups.size()));
  std::vector<std::unique_ptr<gen::TemplateSet>> sets;  // one per worker but the first
  for (unsigned t = 1; t < threads; ++t) {
    sets.push_back(gen::TemplateSet::load(templatesDir, session.sources, session.diags));
    if (!sets.back()) return session.finish();  // the files changed since the first load
  }
  parallelFor(groups.size(), threads, [&](std::size_t k, unsigned worker) {
    generate(*groups[k], worker == 0 ? *templates : *sets[worker - 1]);
  });
  if (options.depfile && !options.listOutputs && !session.diags.hasErrors())
    gen::writeDepfile(session.workspace, *options.depfile, outDir, groups);
  int status = session.finish();
  if (!options.listOutputs && status == kExitOk) {
    std::cerr << "scc generate: " << counts.written << " written, " << counts.unchanged
              << " unchanged\n";
  }
  return status;
}

}  // namespace scc::tools
