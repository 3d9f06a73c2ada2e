#include "scc/support/SourceManager.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstring>

namespace scc {
namespace {

constexpr std::size_t kFirstBlock = std::size_t{1} << 20;     // 1 MiB, then doubling up to
constexpr std::size_t kLargestBlock = std::size_t{32} << 20;  // 32 MiB
constexpr std::size_t kHugePagesFrom = std::size_t{4} << 20;  // ask for huge pages from 4 MiB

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

SourceManager::~SourceManager() {
  for (const Block& b : blocks_) {
    if (b.mapped) {
      munmap(b.data, b.size);
    } else {
      delete[] b.data;
    }
  }
}

namespace {

// A block of at least `size` bytes, mapped at once where possible.
template <typename Block>
Block newBlock(std::size_t size) {
  Block b;
  b.size = size;
  void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p != MAP_FAILED) {
    b.data = static_cast<char*>(p);
    b.mapped = true;
#ifdef MADV_HUGEPAGE
    if (size >= kHugePagesFrom) madvise(p, size, MADV_HUGEPAGE);  // a hint; fine if refused
#endif
  } else {
    b.data = new char[size];
  }
  return b;
}

}  // namespace

// Whether AddressSanitizer instruments this build (clang: __has_feature; GCC: the macro).
#if defined(__SANITIZE_ADDRESS__)
#define SCC_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SCC_ADDRESS_SANITIZER 1
#endif
#endif

char* SourceManager::allocateText(std::size_t size) {
#ifdef SCC_ADDRESS_SANITIZER
  // Under AddressSanitizer (tests/fuzz) every text is a heap allocation of its own, so that a
  // read past the end of a file's text is reported; in a shared block it would read the next
  // file's text unnoticed.
  Block own;
  own.data = new char[size];
  own.size = size;
  own.used = size;
  blocks_.push_back(own);
  return own.data;
#endif
  if (!blocks_.empty() && blocks_.back().size - blocks_.back().used >= size) {
    Block& b = blocks_.back();
    char* out = b.data + b.used;
    b.used += size;
    return out;
  }
  std::size_t next =
      blocks_.empty() ? kFirstBlock : std::min(blocks_.back().size * 2, kLargestBlock);
  if (size > next / 2) {
    // A text this large gets a block of its own, put before the block being filled.
    auto b = newBlock<Block>(size);
    b.used = size;
    blocks_.insert(blocks_.empty() ? blocks_.end() : blocks_.end() - 1, b);
    return b.data;
  }
  auto b = newBlock<Block>(next);
  b.used = size;
  blocks_.push_back(b);
  return b.data;
}

FileId SourceManager::addFile(std::string path, std::string contents) {
  std::lock_guard lock(mutex_);
  std::string_view text;
  if (!contents.empty()) {
    char* at = allocateText(contents.size());
    std::memcpy(at, contents.data(), contents.size());
    text = std::string_view(at, contents.size());
  }
  files_.emplace_back(std::move(path), text);
  return static_cast<FileId>(files_.size() - 1);
}

FileId SourceManager::addPath(std::string path) {
  return addFile(std::move(path), {});
}

const SourceManager::File* SourceManager::find(FileId id) const {
  std::lock_guard lock(mutex_);
  return id < files_.size() ? &files_[id] : nullptr;
}

const std::vector<std::uint32_t>& SourceManager::lineStarts(const File& f) {
  std::call_once(f.linesOnce, [&] { f.lineStarts = computeLineStarts(f.contents); });
  return f.lineStarts;
}

const std::string& SourceManager::path(FileId id) const {
  static const std::string kNone = "<unknown>";
  const File* f = find(id);
  return f != nullptr ? f->path : kNone;
}

std::string_view SourceManager::contents(FileId id) const {
  const File* f = find(id);
  return f != nullptr ? f->contents : std::string_view();
}

std::size_t SourceManager::fileCount() const {
  std::lock_guard lock(mutex_);
  return files_.size();
}

std::string_view SourceManager::lineText(FileId id, std::uint32_t line) const {
  const File* f = find(id);
  if (f == nullptr || line == 0) return {};
  const std::vector<std::uint32_t>& starts = lineStarts(*f);
  if (line > starts.size()) return {};
  std::size_t begin = starts[line - 1];
  std::size_t end = line < starts.size() ? starts[line] : f->contents.size();
  std::string_view text(f->contents.data() + begin, end - begin);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
    text.remove_suffix(1);
  return text;
}

SourceLoc SourceManager::locationOf(FileId id, std::size_t offset) const {
  SourceLoc loc;
  loc.file = id;
  const File* f = find(id);
  if (f == nullptr) return loc;
  const std::vector<std::uint32_t>& starts = lineStarts(*f);
  offset = std::min(offset, f->contents.size());
  auto it = std::upper_bound(starts.begin(), starts.end(), offset);
  auto lineIndex = static_cast<std::uint32_t>(it - starts.begin());  // 1-based
  loc.line = lineIndex;
  loc.column = static_cast<std::uint32_t>(offset - starts[lineIndex - 1]) + 1;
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
    while (j < text.size() &&
           (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r'))
      ++j;
    if (j >= text.size() || text[j] != '=') continue;
    ++j;
    while (j < text.size() &&
           (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r'))
      ++j;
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
