#pragma once
// Owns the text of every file scc reads, so diagnostics can name paths, lines and columns and
// show the offending source line. Thread-safe for adding files; reading is lock-free once added.
#include <deque>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "scc/support/SourceLocation.h"

namespace scc {

class SourceManager {
public:
  // Registers a file with its contents; returns its id.
  FileId addFile(std::string path, std::string contents);
  // Registers a path whose contents could not be read (diagnostics still name it).
  FileId addPath(std::string path);

  [[nodiscard]] const std::string& path(FileId id) const;
  [[nodiscard]] std::string_view contents(FileId id) const;
  [[nodiscard]] std::size_t fileCount() const;

  // Text of a 1-based line without its line break ("" if out of range).
  [[nodiscard]] std::string_view lineText(FileId id, std::uint32_t line) const;
  // Line and column (1-based) of a byte offset.
  [[nodiscard]] SourceLoc locationOf(FileId id, std::size_t offset) const;
  // Location of the value of attribute `name` in the start tag that begins at `element`;
  // falls back to `element` when it is not found.
  [[nodiscard]] SourceLoc attributeLoc(SourceLoc element, std::string_view name) const;
  // Location of the first character of the element's text content (after its start tag).
  [[nodiscard]] SourceLoc contentLoc(SourceLoc element) const;

private:
  struct File {
    std::string path;
    std::string contents;
    std::vector<std::uint32_t> lineStarts;  // byte offset of each line's first character
  };
  mutable std::mutex mutex_;
  std::deque<File> files_;  // deque: references stay valid while files are added
};

}  // namespace scc
