#pragma once
// The components a group's <Proxy value="<Lib>.<member>"/> can name, as scc knows them: the
// rows of Components.def.
#include <optional>
#include <span>
#include <string_view>

namespace scc::model {

struct ProxyInfo {
  std::string_view member;     // "kinematicUnit"
  std::string_view component;  // "KinematicUnit": what scc run offers for it
  std::string_view getter;     // "getKinematicUnit": the generated StatechartContext accessor
  std::string_view summary;
  std::string_view header;  // the C++ interface, scc::components::<component>, is declared here
  bool overIce = false;     // served and called over Ice (scc/wire/ComponentKinds.cpp)
};

std::span<const ProxyInfo> knownProxies();
// The member part of "<Lib>.<member>" (nullopt if the value has no dot or an empty part).
std::optional<std::string_view> proxyMember(std::string_view value);
const ProxyInfo* findProxy(std::string_view value);

}  // namespace scc::model
