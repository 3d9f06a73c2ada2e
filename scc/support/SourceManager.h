#pragma once
// Owns the text of every file scc reads, so diagnostics can name paths, lines and columns and
// show the offending source line. Thread-safe: files may be added and read from several
// threads at once. A file's text never moves once added (views into it stay valid for the
// SourceManager's lifetime); its line table is built when first needed.
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "scc/support/SourceLocation.h"

namespace scc {

class SourceManager {
 public:
  SourceManager() = default;
  SourceManager(const SourceManager&) = delete;
  SourceManager& operator=(const SourceManager&) = delete;
  ~SourceManager();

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
    File(std::string p, std::string_view c) : path(std::move(p)), contents(c) {}
    std::string path;
    std::string_view contents;  // in blocks_
    mutable std::once_flag linesOnce;
    mutable std::vector<std::uint32_t> lineStarts;  // byte offset of each line's first character
  };
  // The file, or null; the reference stays valid while files are added.
  [[nodiscard]] const File* find(FileId id) const;
  // Its line table, built on first use.
  static const std::vector<std::uint32_t>& lineStarts(const File& f);
  // Room for `size` bytes of text that never moves (mutex_ held).
  char* allocateText(std::size_t size);

  // A block of memory for file texts: texts are packed into large blocks, each mapped at once
  // (with transparent huge pages where the system offers them), rather than one allocation
  // per file. Tens of megabytes of XML then cost a few dozen page faults, not thousands.
  struct Block {
    char* data = nullptr;
    std::size_t size = 0;
    std::size_t used = 0;
    bool mapped = false;  // from mmap (else new[])
  };

  mutable std::mutex mutex_;
  std::deque<File> files_;  // deque: references stay valid while files are added
  std::vector<Block> blocks_;
};

}  // namespace scc
