#include "scc/support/SourceManager.h"

#include <algorithm>
#include <cstring>

namespace scc {
namespace {

std::vector<std::uint32_t> computeLineStarts(std::string_view text) {
  std::vector<std::uint32_t> starts{0};
  const char* begin = text.data();
  const char* end = begin + text.size();
  for (const char* p = begin; p < end;) {
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (nl == nullptr) break;
    p = static_cast<const char*>(nl) + 1;
    starts.push_back(static_cast<std::uint32_t>(p - begin));
  }
  return starts;
}

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || c == ':';
}

}  // namespace

FileId SourceManager::addFile(std::string path, std::string contents) {
  auto starts = computeLineStarts(contents);
  std::lock_guard lock(mutex_);
  files_.push_back(File{std::move(path), std::move(contents), std::move(starts)});
  return static_cast<FileId>(files_.size() - 1);
}

FileId SourceManager::addPath(std::string path) { return addFile(std::move(path), {}); }

const std::string& SourceManager::path(FileId id) const {
  static const std::string kNone = "<unknown>";
  std::lock_guard lock(mutex_);
  return id < files_.size() ? files_[id].path : kNone;
}

std::string_view SourceManager::contents(FileId id) const {
  std::lock_guard lock(mutex_);
  return id < files_.size() ? std::string_view(files_[id].contents) : std::string_view();
}

std::size_t SourceManager::fileCount() const {
  std::lock_guard lock(mutex_);
  return files_.size();
}

std::string_view SourceManager::lineText(FileId id, std::uint32_t line) const {
  std::lock_guard lock(mutex_);
  if (id >= files_.size() || line == 0) return {};
  const File& f = files_[id];
  if (line > f.lineStarts.size()) return {};
  std::size_t begin = f.lineStarts[line - 1];
  std::size_t end = line < f.lineStarts.size() ? f.lineStarts[line] : f.contents.size();
  std::string_view text(f.contents.data() + begin, end - begin);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

SourceLoc SourceManager::locationOf(FileId id, std::size_t offset) const {
  std::lock_guard lock(mutex_);
  SourceLoc loc;
  loc.file = id;
  if (id >= files_.size()) return loc;
  const File& f = files_[id];
  offset = std::min(offset, f.contents.size());
  auto it = std::upper_bound(f.lineStarts.begin(), f.lineStarts.end(), offset);
  auto lineIndex = static_cast<std::uint32_t>(it - f.lineStarts.begin());  // 1-based
  loc.line = lineIndex;
  loc.column = static_cast<std::uint32_t>(offset - f.lineStarts[lineIndex - 1]) + 1;
  loc.offset = static_cast<std::uint32_t>(offset);
  return loc;
}

SourceLoc SourceManager::attributeLoc(SourceLoc element, std::string_view name) const {
  std::string_view text = contents(element.file);
  if (!element.hasLine() || element.offset >= text.size() || name.empty()) return element;
  char quote = 0;
  for (std::size_t i = element.offset + 1; i < text.size(); ++i) {
    char c = text[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
      continue;
    }
    if (c == '>') break;
    if (isNameChar(text[i - 1]) || text.compare(i, name.size(), name) != 0) continue;
    std::size_t j = i + name.size();
    if (j < text.size() && isNameChar(text[j])) continue;
    while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r')) ++j;
    if (j >= text.size() || text[j] != '=') continue;
    ++j;
    while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r')) ++j;
    return locationOf(element.file, j < text.size() ? j + 1 : i);
  }
  return element;
}

SourceLoc SourceManager::contentLoc(SourceLoc element) const {
  std::string_view text = contents(element.file);
  if (!element.hasLine() || element.offset >= text.size()) return element;
  std::size_t tagEnd = text.find('>', element.offset);
  if (tagEnd == std::string_view::npos || tagEnd + 1 >= text.size()) return element;
  return locationOf(element.file, tagEnd + 1);
}

}  // namespace scc
