#include "scc/tooling/RewriteRun.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "scc/support/Files.h"
#include "scc/tooling/RealPath.h"
#include "scc/tooling/RenameRules.h"
#include "scc/tooling/SharedPch.h"
#include "scc/tooling/SharedUnitScan.h"

namespace scc::tooling {
namespace fs = std::filesystem;

namespace {

// Calls work(i, files) for i in [0, n) on up to `threads` threads, each with its own
// FileManager (Clang's objects are not shared between threads).
void forEachParallel(std::size_t n, unsigned threads,
                     const std::function<void(std::size_t, clang::FileManager*)>& work) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    auto files = newFileManager();
    for (std::size_t i = next++; i < n; i = next++)
      work(i, files.get());
  };
  std::vector<std::jthread> pool;
  for (std::size_t t = 1; t < std::min<std::size_t>(threads, n); ++t)
    pool.emplace_back(worker);
  worker();
}

// One parse: a file on its own, or a group's shared unit (`unit`, which includes `indices`).
struct Task {
  std::size_t job = 0;
  std::vector<std::size_t> indices;  // in job.files
  fs::path unit;
};

struct Outcome {
  RenameResult result;
  std::optional<ParseFailure> failure;
};

class EditFinder {
 public:
  EditFinder(const std::vector<RewriteJob>& jobs, const RewriteOptions& options)
      : jobs_(jobs), options_(options), out_(jobs.size()) {
    std::vector<std::string> pchArgs;
    if (!options.sharedHeaders.empty()) {
      // Without it every file is parsed in full: slower, not different (said once).
      if (auto pch = buildSharedPch(options.sharedHeaders, options.sharedArgs, options.scratchDir,
                                    pchError_))
        pchArgs = {"-include-pch", pch->string()};
    }
    for (const RewriteJob& job : jobs) {
      auto files = std::make_shared<std::set<std::string>>();
      for (const fs::path& f : job.files)
        files->insert(realPath(f));
      files_.push_back(std::move(files));
      rules_.emplace_back(job.renames, job.renamedFiles);
      RunSpec spec{job.files, job.compileArgs, {}};
      plain_.push_back(std::make_unique<FileParser>(spec, std::vector<std::string>{}));
      if (!pchArgs.empty()) withPch_.push_back(std::make_unique<FileParser>(spec, pchArgs));
    }
  }

  std::vector<JobEdits> run(std::string& pchError) {
    pchError = pchError_;
    std::vector<Task> sources, headers;
    for (std::size_t j = 0; j < jobs_.size(); ++j) {
      const std::vector<fs::path>& files = jobs_[j].files;
      std::vector<bool> shared = filesThatMayShareUnit(files, rules_[j]);
      Task unit{j, {}, options_.scratchDir / ("scc-unit-" + std::to_string(j) + ".cpp")};
      for (std::size_t i = 0; i < files.size(); ++i) {
        if (shared[i]) {
          unit.indices.push_back(i);
        } else {
          (isHeaderFile(files[i]) ? headers : sources).push_back({j, {i}, {}});
        }
      }
      if (unit.indices.size() == 1) sources.push_back({j, unit.indices, {}});
      if (unit.indices.size() > 1) {
        if (writeUnit(unit)) {
          sources.insert(sources.begin(), std::move(unit));  // the longest parses first
        } else {
          for (std::size_t i : unit.indices)
            sources.push_back({j, {i}, {}});
        }
      }
    }
    // A unit that does not compile (two files define the same helper, ...) is parsed again
    // file by file, which is how a user's build compiles them.
    std::vector<Task> alone = parse(sources);
    parse(alone);
    std::erase_if(headers, [&](const Task& t) {
      return out_[t.job].result.entered.contains(realPath(jobs_[t.job].files[t.indices[0]]));
    });
    parse(headers);
    for (JobEdits& j : out_)
      j.result.files = nullptr;
    return std::move(out_);
  }

 private:
  // The group's shared unit: its files by absolute path, so that each keeps its own file ID
  // (and the edits their offsets in it).
  bool writeUnit(const Task& unit) const {
    if (options_.scratchDir.empty()) return false;
    std::string text = "// scc clone: the files of one group, parsed as one translation unit.\n";
    for (std::size_t i : unit.indices)
      text += "#include \"" + fs::absolute(jobs_[unit.job].files[i]).string() + "\"\n";
    std::string error;
    return writeFileIfChanged(unit.unit, text, error);
  }

  // Parses the tasks; returns the files of the shared units that did not compile, one task
  // each, still to parse.
  std::vector<Task> parse(const std::vector<Task>& tasks) {
    std::vector<Outcome> outcomes(tasks.size());
    forEachParallel(tasks.size(), std::max(1u, options_.threads),
                    [&](std::size_t i, clang::FileManager* files) {
                      const Task& t = tasks[i];
                      if (!withPch_.empty()) {
                        outcomes[i] = attempt(*withPch_[t.job], t, files);
                        if (!outcomes[i].failure || !t.unit.empty()) return;
                      }
                      outcomes[i] = attempt(*plain_[t.job], t, files);
                    });
    std::vector<Task> again;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      if (!tasks[i].unit.empty() && outcomes[i].failure) {
        for (std::size_t f : tasks[i].indices)
          again.push_back({tasks[i].job, {f}, {}});
      } else {
        merge(tasks[i], std::move(outcomes[i]));
      }
    }
    return again;
  }

  Outcome attempt(const FileParser& parser, const Task& t, clang::FileManager* files) const {
    Outcome o;
    o.result.files = files_[t.job];
    const RenameRules& rules = rules_[t.job];
    const fs::path& file = t.unit.empty() ? jobs_[t.job].files[t.indices.front()] : t.unit;
    o.failure = parser.parse(file, [&] { return makeRenameAction(rules, o.result); }, files);
    return o;
  }

  void merge(const Task& t, Outcome o) {
    JobEdits& j = out_[t.job];
    if (o.failure) j.failures.emplace(t.indices.front(), std::move(*o.failure));
    for (auto& [file, edits] : o.result.edits)
      j.result.edits[file].merge(edits);
    j.result.inMacros.merge(o.result.inMacros);
    j.result.entered.merge(o.result.entered);
  }

  const std::vector<RewriteJob>& jobs_;
  const RewriteOptions& options_;
  std::string pchError_;
  std::vector<JobEdits> out_;
  std::vector<std::shared_ptr<const std::set<std::string>>> files_;
  std::vector<RenameRules> rules_;
  std::vector<std::unique_ptr<FileParser>> plain_, withPch_;
};

}  // namespace

std::vector<JobEdits> findEdits(const std::vector<RewriteJob>& jobs, const RewriteOptions& options,
                                std::string& pchError) {
  return EditFinder(jobs, options).run(pchError);
}

}  // namespace scc::tooling
