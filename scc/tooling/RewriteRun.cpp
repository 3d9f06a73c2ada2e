#include "scc/tooling/RewriteRun.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "scc/tooling/RenameRules.h"
#include "scc/tooling/SharedPch.h"

namespace scc::tooling {
namespace fs = std::filesystem;

namespace {

std::string realPath(const fs::path& p) {
  std::error_code ec;
  return fs::weakly_canonical(p, ec).string();
}

bool isHeader(const fs::path& p) {
  const fs::path e = p.extension();
  return e == ".h" || e == ".hh" || e == ".hpp" || e == ".hxx";
}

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

struct Task {
  std::size_t job = 0;
  std::size_t index = 0;  // in job.files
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
      std::string error;  // without it every file is parsed in full: slower, not different
      if (auto pch =
              buildSharedPch(options.sharedHeaders, options.sharedArgs, options.scratchDir, error))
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

  std::vector<JobEdits> run() {
    std::vector<Task> sources, headers;
    for (std::size_t j = 0; j < jobs_.size(); ++j) {
      for (std::size_t i = 0; i < jobs_[j].files.size(); ++i)
        (isHeader(jobs_[j].files[i]) ? headers : sources).push_back({j, i});
    }
    parse(sources);
    std::erase_if(headers, [&](const Task& t) {
      return out_[t.job].result.entered.contains(realPath(jobs_[t.job].files[t.index]));
    });
    parse(headers);
    for (JobEdits& j : out_)
      j.result.files = nullptr;
    return std::move(out_);
  }

 private:
  void parse(const std::vector<Task>& tasks) {
    std::vector<Outcome> outcomes(tasks.size());
    forEachParallel(tasks.size(), std::max(1u, options_.threads),
                    [&](std::size_t i, clang::FileManager* files) {
                      const Task& t = tasks[i];
                      if (!withPch_.empty()) {
                        outcomes[i] = attempt(*withPch_[t.job], t, files);
                        if (!outcomes[i].failure) return;
                      }
                      outcomes[i] = attempt(*plain_[t.job], t, files);
                    });
    for (std::size_t i = 0; i < tasks.size(); ++i)
      merge(tasks[i], std::move(outcomes[i]));
  }

  Outcome attempt(const FileParser& parser, const Task& t, clang::FileManager* files) const {
    Outcome o;
    o.result.files = files_[t.job];
    const RenameRules& rules = rules_[t.job];
    o.failure = parser.parse(
        jobs_[t.job].files[t.index], [&] { return makeRenameAction(rules, o.result); }, files);
    return o;
  }

  void merge(const Task& t, Outcome o) {
    JobEdits& j = out_[t.job];
    if (o.failure) j.failures.emplace(t.index, std::move(*o.failure));
    for (auto& [file, edits] : o.result.edits)
      j.result.edits[file].merge(edits);
    j.result.inMacros.merge(o.result.inMacros);
    j.result.entered.merge(o.result.entered);
  }

  const std::vector<RewriteJob>& jobs_;
  const RewriteOptions& options_;
  std::vector<JobEdits> out_;
  std::vector<std::shared_ptr<const std::set<std::string>>> files_;
  std::vector<RenameRules> rules_;
  std::vector<std::unique_ptr<FileParser>> plain_, withPch_;
};

}  // namespace

std::vector<JobEdits> findEdits(const std::vector<RewriteJob>& jobs,
                                const RewriteOptions& options) {
  return EditFinder(jobs, options).run();
}

}  // namespace scc::tooling
