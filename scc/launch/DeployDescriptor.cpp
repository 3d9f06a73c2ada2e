#include "scc/launch/DeployDescriptor.h"

#include "scc/io/XmlTextWriter.h"

namespace scc::launch {

namespace {

std::string offererName(const std::string& group) {
  return group + "RemoteStateOfferer";
}

void writeServer(io::XmlTextWriter& w, const DeployPlan& plan, const DeployServer& s) {
  w.start("server");
  w.attribute("id", offererName(s.group));
  w.attribute("exe", plan.offerer);
  w.attribute("activation", "always");  // started with the node, restarted when it dies
  w.element("description",
            "The RemoteStateOfferer of statechart group " + s.group + " (scc-offerer(1))");
  w.element("option", "--group");
  w.element("option", s.group);
  for (const std::string& a : plan.arguments)
    w.element("option", a);
  // The node gives the offerer Offerer.Endpoints and Offerer.AdapterId from this.
  w.start("adapter");
  w.attribute("name", "Offerer");
  w.attribute("id", offererName(s.group));
  w.attribute("endpoints", "tcp -h " + s.address);
  w.end();
  w.end();
}

}  // namespace

std::string writeDeployDescriptor(const DeployPlan& plan, std::string& error) {
  io::XmlTextWriter w;
  if (!plan.comment.empty()) w.comment(" " + plan.comment + " ");
  w.start("icegrid");
  w.start("application");
  w.attribute("name", plan.application);
  for (const DeployNode& n : plan.nodes) {
    w.start("node");
    w.attribute("name", n.name);
    w.element("description", "Offerers listening on " + n.address);
    for (const DeployServer& s : plan.servers) {
      if (s.node == n.name) writeServer(w, plan, s);
    }
    w.end();
  }
  w.end();
  w.end();
  std::optional<std::string> text = w.finish();
  if (!text) {
    error = "libxml2 failed to write the descriptor";
    return {};
  }
  return *text;
}

}  // namespace scc::launch
