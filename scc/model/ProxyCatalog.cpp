#include "scc/model/ProxyCatalog.h"

#include <array>

namespace scc::model {
namespace {

constexpr std::array kProxies = {
#define SCC_COMPONENT(member, Component, getter, header, overIce, summary) \
  ProxyInfo{#member, #Component, #getter, summary, header, (overIce) != 0},
#include "scc/model/Components.def"
#undef SCC_COMPONENT
};

}  // namespace

std::span<const ProxyInfo> knownProxies() {
  return kProxies;
}

std::optional<std::string_view> proxyMember(std::string_view value) {
  std::size_t dot = value.rfind('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == value.size()) return std::nullopt;
  return value.substr(dot + 1);
}

const ProxyInfo* findProxy(std::string_view value) {
  auto member = proxyMember(value);
  if (!member) return nullptr;
  for (const ProxyInfo& p : kProxies) {
    if (p.member == *member) return &p;
  }
  return nullptr;
}

}  // namespace scc::model
