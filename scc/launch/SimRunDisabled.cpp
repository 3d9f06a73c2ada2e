// SimRun in a build without the simulation (SCC_WITH_SIM=OFF): the options are an error.
#include "scc/launch/SimRun.h"

namespace scc::launch {

std::unique_ptr<SimRun> SimRun::start(const RunOptions& options, std::string& error) {
  if (options.scene || options.robot || options.simSpeed || options.simRecord || options.scenario)
    error =
        "this scc was built without the simulation (SCC_WITH_SIM=OFF): --scene, --robot, "
        "--sim-speed, --sim-record and --scenario are not available";
  return nullptr;
}

}  // namespace scc::launch
