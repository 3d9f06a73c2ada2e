#include "scc/wire/ComponentKinds.h"

#include <vector>

#include "scc/wire/ComponentAdapters.h"

namespace scc::wire {

namespace {

// One row per interface: the C++ type T, its Slice proxy P, and the adapter factories.
template <typename T, typename P, std::shared_ptr<Ice::Object> (*MakeServant)(std::shared_ptr<T>),
          std::shared_ptr<T> (*MakeClient)(std::shared_ptr<P>)>
ComponentKind kind(std::string_view component) {
  return ComponentKind{component, typeid(T),
                       [](const std::shared_ptr<void>& object) {
                         return MakeServant(std::static_pointer_cast<T>(object));
                       },
                       [](const std::shared_ptr<Ice::ObjectPrx>& proxy) -> std::shared_ptr<void> {
                         return MakeClient(Ice::uncheckedCast<P>(proxy));
                       }};
}

const std::vector<ComponentKind>& table() {
  namespace c = components;
  // The rows of Components.def with OVER_ICE 1; a row without its Slice interface or adapters
  // does not compile.
#define SCC_KIND_0(Component)
#define SCC_KIND_1(Component) \
  kind<c::Component, Component##Prx, make##Component##Servant, make##Component##Client>(#Component),
#define SCC_COMPONENT(member, Component, getter, header, overIce, summary) \
  SCC_KIND_##overIce(Component)
  static const std::vector<ComponentKind> kinds = {
#include "scc/model/Components.def"
  };
#undef SCC_COMPONENT
#undef SCC_KIND_1
#undef SCC_KIND_0
  return kinds;
}

}  // namespace

std::span<const ComponentKind> componentKinds() {
  return table();
}

const ComponentKind* findComponentKind(std::type_index type) {
  for (const ComponentKind& k : table()) {
    if (k.type == type) return &k;
  }
  return nullptr;
}

const ComponentKind* findComponentKind(std::string_view component) {
  for (const ComponentKind& k : table()) {
    if (k.component == component) return &k;
  }
  return nullptr;
}

}  // namespace scc::wire
