#include "scc/usercode/CloneCode.h"

#include <optional>

#include "scc/support/Files.h"
#include "scc/support/TempFolder.h"
#include "scc/usercode/CompileFlags.h"
#include "scc/usercode/ToolingLoader.h"

namespace scc::usercode {
namespace fs = std::filesystem;

namespace {

SourceLoc fileLoc(const resolve::Workspace& ws, const fs::path& path) {
  return {ws.sources().addPath(path.string()), 0, 0, 0};
}

void fillCopy(const resolve::Workspace& ws, const model::Group& original, clone::OutputFile& f) {
  std::string error;
  auto text = readFile(f.source, error);
  if (!text) {
    ws.diagnostics().report(Rule::IoUnreadable, fileLoc(ws, f.source), error);
    return;
  }
  f.contents = std::move(*text);
  if (f.contents.find(original.name) != std::string::npos) {
    ws.diagnostics().report(
        Rule::CloneFileCopied, fileLoc(ws, f.source),
        "this file names group '" + original.name +
            "'; it is not C++, so scc clone copies it unchanged: check it in the clone");
  }
}

// Every group whose references change: the one being cloned first, then the others.
std::vector<tooling::GroupRename> renamesFor(const clone::ClonePlan& plan,
                                             const clone::PlannedGroup& self) {
  std::vector<tooling::GroupRename> out{{self.name, self.newName}};
  for (const clone::PlannedGroup& p : plan.groups) {
    if (&p != &self && p.action != clone::Action::Leave) out.push_back({p.name, p.newName});
  }
  return out;
}

// What the rewriting of one group's code needs; its headers are generated into `scratch`.
std::optional<tooling::RewriteJob> jobFor(const resolve::Workspace& ws,
                                          const clone::ClonePlan& plan, const clone::ClonedGroup& c,
                                          const std::vector<clone::OutputFile*>& code,
                                          const fs::path& scratch) {
  const model::Group& original = *c.planned->group;
  auto flags = groupCompileFlags(ws, original, scratch);
  if (!flags) return std::nullopt;
  tooling::RewriteJob job;
  job.groupDir = fs::absolute(original.dir);  // Clang runs each file in its own folder
  job.compileArgs = *flags;
  job.renames = renamesFor(plan, *c.planned);
  for (const clone::OutputFile* f : code) {
    job.files.push_back(fs::absolute(f->source));
    job.renamedFiles[f->source.filename().string()] = f->path.filename().string();
  }
  job.renamedFiles[original.name + "StatechartContext.generated.h"] =
      c.group.name + "StatechartContext.generated.h";
  return job;
}

bool loadedTooling(const resolve::Workspace& ws, const clone::ClonedGroup& c,
                   const std::vector<clone::OutputFile*>& code, tooling::Tooling*& tool) {
  if (tool != nullptr) return true;
  std::string error;
  tool = loadTooling(error);
  if (tool != nullptr) return true;
  ws.diagnostics()
      .report(Rule::CloneNoTooling, fileLoc(ws, code.front()->source),
              "group '" + c.planned->group->name +
                  "' has C++ user code, which scc clone rewrites with Clang, but " + error)
      .note("build scc with SCC_WITH_TOOLING=ON (Debian: libclang-19-dev, llvm-19-dev)");
  return false;
}

}  // namespace

void fillCodeAndCopies(const resolve::Workspace& ws, const clone::ClonePlan& plan,
                       std::vector<clone::ClonedGroup>& clones, unsigned threads) {
  // All groups' code is rewritten in one go: one precompiled header, all threads busy.
  tooling::Tooling* tool = nullptr;
  std::string scratchError;
  std::optional<TempFolder> scratch = TempFolder::create(scratchError);
  std::vector<tooling::RewriteJob> jobs;
  std::vector<std::vector<clone::OutputFile*>> codeOfJob;
  for (clone::ClonedGroup& c : clones) {
    std::vector<clone::OutputFile*> code;
    for (clone::OutputFile& f : c.files) {
      if (f.kind == clone::FileKind::Copy) fillCopy(ws, *c.planned->group, f);
      if (f.kind == clone::FileKind::Code) code.push_back(&f);
    }
    if (code.empty() || !loadedTooling(ws, c, code, tool)) continue;
    if (!scratch) {
      ws.diagnostics().report(Rule::CloneWriteFailed, fileLoc(ws, code.front()->source),
                              "the C++ of group '" + c.planned->group->name +
                                  "' is parsed with its generated headers, but " + scratchError);
      continue;
    }
    if (auto job = jobFor(ws, plan, c, code, scratch->path())) {
      jobs.push_back(std::move(*job));
      codeOfJob.push_back(std::move(code));
    }
  }
  if (jobs.empty()) return;
  tooling::RewriteOptions options;
  options.threads = threads;
  options.sharedHeaders = {kSharedHeader};
  options.sharedArgs = sharedCompileFlags();
  options.scratchDir = scratch->path();
  auto texts = tool->rewrite(jobs, options, ws.sources(), ws.diagnostics());
  for (const auto& code : codeOfJob) {
    for (clone::OutputFile* f : code) {
      auto it = texts.find(fs::absolute(f->source));
      if (it != texts.end()) f->contents = it->second;
    }
  }
}

}  // namespace scc::usercode
