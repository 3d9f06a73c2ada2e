#pragma once
// Serves the components of this process (a simulated robot's, for scc run --scene) as Ice
// objects, so that groups in other processes can use them (paper 3.3.6, 5.1): each component
// under every identity a group may look it up by (IceComponents.h: componentNames), on an
// adapter of its own. The caller makes them findable: it registers proxies() with its
// locator as well-known objects (LocalLocator::addObject).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Ice/Ice.h>

#include "scc/runtime/StatechartContext.h"

namespace scc::wire {

class ComponentServer {
 public:
  // `names`: Ice identity -> proxy key ("handUnit" -> "RobotAPIInterfaces.handUnit"). The key's
  // member says which component it is (scc's proxy catalogue); keys whose component `local`
  // does not have (no platform on this robot) or that does not travel over Ice are skipped.
  // `local` must outlive the server.
  ComponentServer(const std::shared_ptr<Ice::Communicator>& communicator,
                  const runtime::ComponentDirectory& local,
                  const std::map<std::string, std::string>& names,
                  const std::string& endpoints = "tcp -h 127.0.0.1 -p 0");
  ~ComponentServer();  // the objects go away (their callers see the component gone)
  ComponentServer(const ComponentServer&) = delete;
  ComponentServer& operator=(const ComponentServer&) = delete;

  // Serves one more object on the same adapter (the condition handler), under `identity`.
  void add(const std::shared_ptr<Ice::Object>& servant, const std::string& identity,
           const std::string& what);
  [[nodiscard]] const std::vector<std::shared_ptr<Ice::ObjectPrx>>& proxies() const {
    return proxies_;
  }
  // "handUnit (HandUnit)", one per served identity, for the user.
  [[nodiscard]] std::vector<std::string> served() const { return served_; }

 private:
  std::shared_ptr<Ice::ObjectAdapter> adapter_;
  std::vector<std::shared_ptr<Ice::ObjectPrx>> proxies_;
  std::vector<std::string> served_;
};

}  // namespace scc::wire
