#pragma once
// Small file-system helpers shared by the stages; errors are returned, never thrown.
#include <filesystem>
#include <optional>
#include <string>

namespace scc {

// Reads a whole regular file. On failure returns nullopt and sets `error` to a sentence that
// says what went wrong ("is a directory", "permission denied", ...).
std::optional<std::string> readFile(const std::filesystem::path& path, std::string& error);
// The same, and on failure sets `notFound` to whether nothing exists at `path` (as isMissing
// would say), so that a caller need not look the path up a second time.
std::optional<std::string> readFile(const std::filesystem::path& path, std::string& error,
                                    bool& notFound);

// True only if nothing exists at `path` (no such file, or a parent is missing). A path that
// cannot be examined (a symlink loop, no permission) is not missing: reading it says why.
bool isMissing(const std::filesystem::path& path);

// True if `relative`, a path written in a file, stays inside the folder it is relative to: not
// absolute and not leaving it through "..". Decided on the text alone, so a path that escapes
// is refused before anything is read.
bool staysInside(const std::filesystem::path& relative);

// True unless `path`, with every symbolic link resolved, lies outside `base` (resolved too).
// git and tar keep symlinks: one in a package that points at /etc/passwd or /proc/self/environ
// must not make scc read, and quote, that file. Paths that cannot be resolved count as inside
// (reading them reports the real error).
bool resolvesInside(const std::filesystem::path& base, const std::filesystem::path& path);

// Writes `contents` to `path` through a temporary file in the same folder and a rename, so that
// a failure leaves no half-written file; a symlink at `path` is replaced, not written through.
// The file gets `perms`, else those of a file created as usual (0666 less the umask).
bool replaceFile(const std::filesystem::path& path, const std::string& contents,
                 std::optional<std::filesystem::perms> perms, std::string& error);

// Writes `contents` (through replaceFile) unless the file already holds exactly that; returns true
// if it wrote. On failure sets `error` and returns false.
bool writeFileIfChanged(const std::filesystem::path& path, const std::string& contents,
                        std::string& error, bool* wrote = nullptr);

// True if `path`, once made absolute and normalised (symlinks resolved for the existing
// part), lies inside `root`. Used to refuse output that would escape the user's folder.
bool isWithin(const std::filesystem::path& root, const std::filesystem::path& path);

// Path as the user should read it: relative to the current directory when it is below it.
std::string displayPath(const std::filesystem::path& path);

}  // namespace scc
