#include "scc/launch/SimScenario.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <Ice/Ice.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

#include "scc/runtime/components/ForceTorqueObserver.h"
#include "scc/runtime/components/HandUnit.h"
#include "scc/runtime/components/KinematicUnit.h"
#include "scc/runtime/components/KinematicUnitObserver.h"
#include "scc/runtime/components/ObjectMemoryObserver.h"
#include "scc/runtime/components/PlatformUnit.h"
#include "scc/runtime/components/RobotStateComponent.h"
#include "scc/runtime/components/Simulator.h"
#include "scc/runtime/components/TCPControlUnit.h"
#include "scc/support/Text.h"

namespace scc::launch {
namespace fs = std::filesystem;

namespace {

// ArmarX application name -> the simulated component it stands for; nullopt for the runtime's
// own pieces, which every scc run has anyway.
const std::map<std::string, std::optional<std::type_index>>& applicationTable() {
  static const std::map<std::string, std::optional<std::type_index>> table = {
      {"KinematicUnitSimulation", typeid(components::KinematicUnit)},
      {"KinematicUnit", typeid(components::KinematicUnit)},
      {"KinematicUnitObserver", typeid(components::KinematicUnitObserver)},
      {"HandUnitSimulation", typeid(components::HandUnit)},
      {"HandUnit", typeid(components::HandUnit)},
      {"PlatformUnitSimulation", typeid(components::PlatformUnit)},
      {"PlatformUnit", typeid(components::PlatformUnit)},
      {"RobotStateComponent", typeid(components::RobotStateComponent)},
      {"TCPControlUnit", typeid(components::TCPControlUnit)},
      {"ForceTorqueObserver", typeid(components::ForceTorqueObserver)},
      {"ObjectMemoryObserver", typeid(components::ObjectMemoryObserver)},
      {"ArmarXSimulator", typeid(components::Simulator)},
      {"SimulatorApp", typeid(components::Simulator)},
      {"XMLRemoteStateOfferer", std::nullopt},
      {"ConditionHandler", std::nullopt},
      {"SystemObserver", std::nullopt},
  };
  return table;
}

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* v = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (v == nullptr) return "";
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

bool named(xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE &&
         xmlStrcmp(node->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

// ArmarX's scenario manager keeps an application's properties in config/<name>.cfg, or
// config/<name>.<instance>.cfg for a named instance.
std::optional<std::string> robotFileOf(const fs::path& dir, const std::string& name,
                                       const std::string& instance) {
  const fs::path cfg =
      dir / "config" / (instance.empty() ? name + ".cfg" : name + "." + instance + ".cfg");
  std::error_code ec;
  if (!fs::is_regular_file(cfg, ec)) return std::nullopt;
  Ice::PropertiesPtr properties = Ice::createProperties();
  properties->load(cfg.string());  // throws Ice::FileException / Ice::SyscallException
  std::string robot = properties->getProperty("ArmarX." + name + ".RobotFileName");
  if (robot.empty()) return std::nullopt;
  fs::path p(robot);
  return (p.is_relative() ? dir / p : p).lexically_normal().string();
}

}  // namespace

std::vector<std::string> simScenarioApplications() {
  std::vector<std::string> names;
  for (const auto& [name, component] : applicationTable())
    names.push_back(name);
  return names;
}

Expected<SimScenario> loadSimScenario(const std::string& path) {
  // From memory: scc's libxml2 settings (scc/io) give the parser no file access of its own.
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot read it"};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  xmlResetLastError();
  xmlDoc* doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), path.c_str(), nullptr,
                              XML_PARSE_NONET | XML_PARSE_NOWARNING | XML_PARSE_NOERROR);
  if (doc == nullptr) {
    const xmlError* e = xmlGetLastError();
    std::string why = e != nullptr && e->message != nullptr ? e->message : "not well-formed XML\n";
    if (!why.empty() && why.back() == '\n') why.pop_back();
    return Error{path + (e != nullptr && e->line > 0 ? ":" + std::to_string(e->line) : "") + ": " +
                 why};
  }
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> owner(doc, xmlFreeDoc);
  auto at = [&](xmlNode* node) { return path + ":" + std::to_string(xmlGetLineNo(node)) + ": "; };
  xmlNode* root = xmlDocGetRootElement(doc);
  if (root == nullptr || !named(root, "scenario"))
    return Error{at(root) + "not an ArmarX scenario (the root element must be <scenario>)"};

  SimScenario s;
  s.file = path;
  s.name = attribute(root, "name");
  const fs::path dir = fs::path(path).parent_path();
  for (xmlNode* n = root->children; n != nullptr; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    if (!named(n, "application"))
      return Error{at(n) + "unexpected <" + reinterpret_cast<const char*>(n->name) +
                   "> (a scenario lists <application> elements)"};
    const std::string name = attribute(n, "name");
    if (attribute(n, "enabled") == "false") continue;
    const auto& table = applicationTable();
    const auto it = table.find(name);
    if (it == table.end())
      return Error{at(n) + "application '" + name + "' has no simulated counterpart" +
                   didYouMean(name, simScenarioApplications()) + "; scc knows " +
                   join(simScenarioApplications(), ", ")};
    s.applications.push_back(name);
    if (it->second) s.components.insert(*it->second);
    try {
      if (auto robot = robotFileOf(dir, name, attribute(n, "instance")); robot)
        s.robotFile = *robot;
    } catch (const Ice::Exception& e) {
      return Error{at(n) + "application '" + name + "': cannot read its config: " + e.what()};
    }
  }
  return s;
}

}  // namespace scc::launch
