#pragma once
// What a run is asked to do, as `scc run`'s options give it (tools/Main.cpp fills it).
#include <optional>
#include <string>
#include <vector>

#include "scc/resolve/PackagePath.h"

namespace scc::launch {

using resolve::PackagePathOptions;

struct RunOptions {
  PackagePathOptions paths;
  std::optional<std::string> profile;
  bool singleProcess = false;
  std::vector<std::string> inputs;  // NAME=JSON
  std::optional<std::string> trace;
  std::optional<std::string> result;
  std::optional<long> timeoutMs;
  std::vector<std::string> plugins;      // --plugin FILE
  std::vector<std::string> pluginPaths;  // --plugin-path DIR
  // A simulated robot (SimRun.h): --scene FILE.scene.json or --robot FILE.urdf.
  std::optional<std::string> scene;
  std::optional<std::string> robot;
  std::optional<std::string> simSpeed;   // N or "max"
  std::optional<std::string> simRecord;  // --sim-record FILE.csv (SimRecord.h)
  std::optional<std::string> scenario;   // --scenario FILE.scx (SimScenario.h)
  // --sim-offerers: with a simulated robot, the other groups run in offerers anyway and use
  // its components over Ice (served by this process).
  bool simOfferers = false;
  // Deployed offerers (scc deploy): found through this locator (IceGrid's registry) or the
  // Ice.Default.Locator of an Ice properties file, instead of started by scc run.
  std::optional<std::string> locator;    // --locator PROXY
  std::optional<std::string> iceConfig;  // --ice-config FILE
  // How long the top state's group waits for its components (its Proxies) over Ice.
  int componentTimeoutMs = 20000;
  // --monitor [HOST:]PORT: the live view (MonitorRun.h); --monitor-wait: start the chart only
  // once a page reads it (at most 60 s).
  std::optional<std::string> monitor;
  bool monitorWait = false;
  // --break STATE[,...]: pause before entering these states (Breakpoints.h).
  std::vector<std::string> breaks;
  std::string groupFile;
  std::string state;
};

}  // namespace scc::launch
