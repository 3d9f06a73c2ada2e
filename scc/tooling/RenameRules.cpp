#include "scc/tooling/RenameRules.h"

namespace scc::tooling {

namespace {

constexpr std::string_view kOfferer = "RemoteStateOfferer";

bool continuesName(char c) {
  return (c >= 'A' && c <= 'Z') || c == '_';
}

}  // namespace

std::optional<std::string> RenameRules::namespaceName(std::string_view name) const {
  for (const GroupRename& r : renames_) {
    if (name == r.from) return r.to;
  }
  return std::nullopt;
}

std::optional<std::string> RenameRules::prefixedName(std::string_view name) const {
  const GroupRename* best = nullptr;
  for (const GroupRename& r : renames_) {
    if (name.size() > r.from.size() && name.substr(0, r.from.size()) == r.from &&
        continuesName(name[r.from.size()]) &&
        (best == nullptr || r.from.size() > best->from.size())) {
      best = &r;
    }
  }
  if (best == nullptr) return std::nullopt;
  return best->to + std::string(name.substr(best->from.size()));
}

std::optional<std::string> RenameRules::includePath(std::string_view path) const {
  std::string out;
  bool changed = false;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t slash = path.find('/', start);
    bool last = slash == std::string_view::npos;
    std::string part(path.substr(start, last ? std::string_view::npos : slash - start));
    if (last) {
      if (auto it = files_.find(part); it != files_.end() && it->second != part) {
        part = it->second;
        changed = true;
      }
    } else if (auto ns = namespaceName(part)) {
      part = *ns;  // the group's folder is named after the group
      changed = true;
    }
    out += part;
    if (last) break;
    out += '/';
    start = slash + 1;
  }
  if (!changed) return std::nullopt;
  return out;
}

std::optional<std::string> RenameRules::stringLiteral(std::string_view text) const {
  if (auto ns = namespaceName(text)) return ns;
  if (text.size() > kOfferer.size() && text.substr(text.size() - kOfferer.size()) == kOfferer) {
    if (auto g = namespaceName(text.substr(0, text.size() - kOfferer.size())))
      return *g + std::string(kOfferer);
  }
  return std::nullopt;
}

}  // namespace scc::tooling
