#include "scc/clone/CloneWriter.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "scc/support/Files.h"

namespace scc::clone {
namespace fs = std::filesystem;

namespace {

SourceLoc fileLoc(SourceManager& sources, const fs::path& path) {
  return {sources.addPath(path.string()), 0, 0, 0};
}

bool existsAlready(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

enum class WriteResult { Written, Exists, Failed };

// O_EXCL: the check and the creation are one step, so nothing that exists is ever replaced.
WriteResult writeNewFile(const fs::path& path, const std::string& contents, std::string& error) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return WriteResult::Exists;
    error = std::strerror(errno);
    return WriteResult::Failed;
  }
  std::size_t done = 0;
  while (done < contents.size()) {
    ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = std::strerror(errno);
      ::close(fd);
      return WriteResult::Failed;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    error = std::strerror(errno);
    return WriteResult::Failed;
  }
  return WriteResult::Written;
}

}  // namespace

bool checkOutputs(const std::vector<ClonedGroup>& clones, SourceManager& sources,
                  DiagnosticEngine& diags) {
  bool ok = true;
  std::set<fs::path> seen;
  for (const ClonedGroup& c : clones) {
    for (const OutputFile& f : c.files) {
      if (!isWithin(c.root, f.path)) {
        diags.report(Rule::CloneOutsideInto, fileLoc(sources, f.path),
                     "the clone of group '" + c.planned->name +
                         "' would write this file outside '" + c.root.string() +
                         "'; nothing was written");
        ok = false;
      } else if (existsAlready(f.path) || !seen.insert(f.path.lexically_normal()).second) {
        diags
            .report(Rule::CloneTargetExists, fileLoc(sources, f.path),
                    "file exists already; scc clone never overwrites, so nothing was written")
            .note("it would be the clone of '" + f.source.string() + "'");
        ok = false;
      }
    }
  }
  return ok;
}

std::size_t writeOutputs(const std::vector<ClonedGroup>& clones, SourceManager& sources,
                         DiagnosticEngine& diags) {
  std::size_t written = 0;
  for (const ClonedGroup& c : clones) {
    for (const OutputFile& f : c.files) {
      std::error_code ec;
      fs::create_directories(f.path.parent_path(), ec);
      std::string error = ec ? ec.message() : std::string();
      WriteResult r = ec ? WriteResult::Failed : writeNewFile(f.path, f.contents, error);
      if (r == WriteResult::Written) {
        ++written;
      } else if (r == WriteResult::Exists) {
        diags.report(Rule::CloneTargetExists, fileLoc(sources, f.path),
                     "file appeared while scc clone ran; it was not overwritten");
      } else {
        diags.report(Rule::CloneWriteFailed, fileLoc(sources, f.path), "cannot write: " + error);
      }
    }
  }
  return written;
}

}  // namespace scc::clone
