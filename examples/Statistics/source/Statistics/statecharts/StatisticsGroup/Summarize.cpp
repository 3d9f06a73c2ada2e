// User code of StatisticsGroup: the statistics of a list, computed in run() (a long
// computation belongs there, not in onEnter) with a stop check in the loop.
#include <algorithm>
#include <sstream>
#include <vector>

#include "runtime/Plugin.h"
#include "runtime/UserState.h"

namespace StatisticsGroup {

class Summarize : public scc::runtime::UserState {
public:
  void onEnter() override {
    // Coordination only: decide at once when there is nothing to do.
    if (getInput<std::vector<float>>("values").empty()) sendEvent("Empty");
  }

  void run() override {
    auto values = getInput<std::vector<float>>("values");
    if (values.empty()) return;
    float sum = 0;
    float maximum = values.front();
    for (float v : values) {
      if (isRunningTaskStopped()) return;  // the state was left: results would be ignored
      sum += v;
      maximum = std::max(maximum, v);
    }
    float mean = sum / static_cast<float>(values.size());
    std::ostringstream summary;
    summary << values.size() << " values, mean " << mean << ", maximum " << maximum;
    setOutput("mean", mean);
    setOutput("maximum", maximum);
    setOutput("summary", summary.str());
    sendEvent("Done");
  }
};

}  // namespace StatisticsGroup

SCC_STATECHART_PLUGIN(registry) { registry.add<StatisticsGroup::Summarize>("StatisticsGroup", "Summarize"); }
