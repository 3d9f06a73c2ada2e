#include "scc/support/Files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <system_error>

namespace scc {
namespace fs = std::filesystem;

bool isMissing(const fs::path& path) {
  std::error_code ec;
  return fs::status(path, ec).type() == fs::file_type::not_found;
}

bool staysInside(const fs::path& relative) {
  if (relative.empty() || relative.has_root_path()) return false;
  fs::path normal = relative.lexically_normal();
  return normal.empty() || *normal.begin() != "..";
}

bool resolvesInside(const fs::path& base, const fs::path& path) {
  std::error_code ec;
  fs::path realBase = fs::canonical(base, ec);
  if (ec) return true;
  fs::path real = fs::weakly_canonical(path, ec);
  if (ec) return true;
  auto [b, r] = std::mismatch(realBase.begin(), realBase.end(), real.begin(), real.end());
  return b == realBase.end();
}

std::optional<std::string> readFile(const fs::path& path, std::string& error) {
  bool notFound = false;
  return readFile(path, error, notFound);
}

std::optional<std::string> readFile(const fs::path& path, std::string& error, bool& notFound) {
  notFound = false;
  // One stat, open, read and close per file, the fewest system calls that still tell a missing
  // file, a folder and a FIFO apart before opening (every state file of a package path comes
  // through here, and system calls are dear in a VM). The messages are those of
  // std::filesystem::status, which this replaces.
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) {
    int err = errno;
    if (err == ENOENT || err == ENOTDIR) {
      error = "no such file";
      notFound = true;
    } else {  // a symlink loop, a folder on the way that may not be searched, ...
      error = std::error_code(err, std::generic_category()).message();
    }
    return std::nullopt;
  }
  if (S_ISDIR(st.st_mode)) {
    error = "is a directory, not a file";
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    error = "is not a regular file";
    return std::nullopt;
  }
  // open/read rather than stdio: no stream buffer, no second copy.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = std::strerror(errno);
    return std::nullopt;
  }
  const auto expected = st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
  std::string data;
  // One byte more than expected: a file that grew since the stat shows in a full buffer.
  data.resize(expected + 1);
  std::size_t used = 0;
  for (;;) {
    if (used == data.size()) data.resize(data.size() * 2);
    ssize_t n = ::read(fd, data.data() + used, data.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      int savedErrno = errno;
      ::close(fd);
      error = std::strerror(savedErrno);
      return std::nullopt;
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
    // Exactly the size stat gave, the usual case: done without another read to see the end.
    if (used == expected) break;
  }
  ::close(fd);
  data.resize(used);
  return data;
}

namespace {

// The permissions of a file created as usual: 0666 less the umask. Read from /proc, since
// umask() can only be read by setting it, which would race with threads creating files.
fs::perms newFilePerms() {
  static const fs::perms perms = [] {
    unsigned mask = 022;
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("Umask:", 0) == 0)
        mask = static_cast<unsigned>(std::stoul(line.substr(6), nullptr, 8));
    }
    return static_cast<fs::perms>(0666U & ~mask);
  }();
  return perms;
}

}  // namespace

bool replaceFile(const fs::path& path, const std::string& contents, std::optional<fs::perms> perms,
                 std::string& error) {
  fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  // mkstemp creates the file exclusively: a file or symlink that someone placed at a guessed
  // name is never written through.
  std::string tmp = (dir / ("." + path.filename().string() + ".scc-XXXXXX")).string();
  int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    error = "cannot write in " + dir.string() + ": " + std::strerror(errno);
    return false;
  }
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = "cannot write " + tmp + ": " + std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // Best effort: a file that could be written keeps working with mkstemp's 0600.
  (void)::fchmod(fd, static_cast<mode_t>(perms.value_or(newFilePerms())));
  if (::close(fd) != 0) {
    error = "cannot write " + tmp + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot replace " + path.string() + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

bool writeFileIfChanged(const fs::path& path, const std::string& contents, std::string& error,
                        bool* wrote) {
  if (wrote != nullptr) *wrote = false;
  std::string ignored;
  bool notFound = false;
  if (auto existing = readFile(path, ignored, notFound); existing && *existing == contents)
    return true;
  std::error_code ec;
  // A symlink stays a symlink: the file it points to is rewritten (callers that must stay
  // inside a folder check the resolved path, see isWithin).
  fs::path target = path;
  bool link =
      fs::is_symlink(fs::symlink_status(path, ec));  // a file that is not there yet: no link
  ec.clear();
  if (link) target = fs::canonical(path, ec);
  if (ec) {
    error = "cannot resolve the symbolic link " + path.string() + ": " + ec.message();
    return false;
  }
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) {
    error = "cannot create folder " + target.parent_path().string() + ": " + ec.message();
    return false;
  }
  // The rewritten file keeps the permissions the user gave the old one.
  std::optional<fs::perms> perms;
  if (notFound && !link) {
    // a new file: nothing to keep
  } else if (auto st = fs::status(target, ec); !ec && fs::exists(st)) {
    perms = st.permissions();
  }
  ec.clear();
  if (!replaceFile(target, contents, perms, error)) return false;
  if (wrote != nullptr) *wrote = true;
  return true;
}

bool isWithin(const fs::path& root, const fs::path& path) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(root, ec), ec);
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  auto rit = r.begin();
  auto pit = p.begin();
  for (; rit != r.end(); ++rit, ++pit) {
    if (rit->empty()) continue;  // trailing separator
    if (pit == p.end() || *rit != *pit) return false;
  }
  return true;
}

std::string displayPath(const fs::path& path) {
  std::error_code ec;
  if (path.is_relative()) return path.lexically_normal().string();
  fs::path cwd = fs::current_path(ec);
  if (ec) return path.string();
  fs::path rel = path.lexically_relative(cwd);
  if (!rel.empty() && *rel.begin() != "..") return rel.string();
  return path.string();
}

}  // namespace scc
