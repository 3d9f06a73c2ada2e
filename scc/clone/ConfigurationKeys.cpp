#include "scc/clone/ConfigurationKeys.h"

namespace scc::clone {

namespace {

constexpr std::string_view kArmarX = "ArmarX.";
constexpr std::string_view kOfferer = "RemoteStateOfferer";

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

std::optional<std::string> offererGroupOfKey(std::string_view key) {
  if (key.substr(0, kArmarX.size()) != kArmarX) return std::nullopt;
  std::string_view rest = key.substr(kArmarX.size());
  std::size_t dot = rest.find('.');
  std::string_view component = rest.substr(0, dot);
  if (component.size() <= kOfferer.size() ||
      component.substr(component.size() - kOfferer.size()) != kOfferer) {
    return std::nullopt;
  }
  return std::string(component.substr(0, component.size() - kOfferer.size()));
}

std::vector<PropertyKey> propertyKeys(std::string_view text) {
  std::vector<PropertyKey> out;
  std::size_t lineStart = 0;
  while (lineStart <= text.size()) {
    std::size_t lineEnd = text.find('\n', lineStart);
    if (lineEnd == std::string_view::npos) lineEnd = text.size();
    std::size_t i = lineStart;
    while (i < lineEnd && isBlank(text[i]))
      ++i;
    if (i < lineEnd && text[i] != '#' && text[i] != '!') {
      std::size_t eq = text.find('=', i);
      std::size_t end = eq == std::string_view::npos || eq > lineEnd ? lineEnd : eq;
      std::size_t keyEnd = end;
      while (keyEnd > i && isBlank(text[keyEnd - 1]))
        --keyEnd;
      if (keyEnd > i) out.push_back({i, std::string(text.substr(i, keyEnd - i))});
    }
    lineStart = lineEnd + 1;
  }
  return out;
}

std::string renameOfferersInKeys(
    std::string_view text,
    const std::function<std::optional<std::string>(std::string_view)>& rename) {
  std::string out;
  std::size_t copied = 0;
  for (const PropertyKey& k : propertyKeys(text)) {
    auto group = offererGroupOfKey(k.key);
    if (!group) continue;
    auto newName = rename(*group);
    if (!newName) continue;
    std::size_t at = k.offset + kArmarX.size();
    out.append(text.substr(copied, at - copied));
    out += *newName;
    copied = at + group->size();
  }
  out.append(text.substr(copied));
  return out;
}

}  // namespace scc::clone
