// The plan-step source of the planning example (paper, Figure 15): reads step `index` of the
// plan, "<Skill> key=value ...", and hands the skill's name and parameters to the
// DynamicRemoteState that runs it. It checks nothing about the skill: whether the state exists
// and takes these parameters is the DynamicRemoteState's check when it is entered.
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scc/runtime/Plugin.h"
#include "scc/runtime/UserState.h"

namespace PlanningSkillsGroup {

using scc::runtime::UserState;

class NextPlanStep : public UserState {
 public:
  void onEnter() override {
    auto plan = getInput<std::vector<std::string>>("plan");
    int index = getInput<int>("index");
    if (index < 0 || index >= static_cast<int>(plan.size())) {
      setOutput("next", index);
      sendEvent("PlanDone");
      return;
    }
    std::istringstream step(plan[static_cast<std::size_t>(index)]);
    std::string skill, word;
    step >> skill;
    if (skill.empty())
      throw std::invalid_argument("plan step " + std::to_string(index) + " is empty");
    setOutput("proxyName", std::string("PlanningSkillsGroupRemoteStateOfferer"));
    setOutput("stateName", skill);
    while (step >> word) {
      auto eq = word.find('=');
      if (eq == std::string::npos) {
        throw std::invalid_argument("plan step " + std::to_string(index) + ": '" + word +
                                    "' is not key=value");
      }
      std::string key = word.substr(0, eq), value = word.substr(eq + 1);
      if (key == "height") {
        setOutput("height", std::stof(value));
      } else if (key == "target" || key == "object") {
        setOutput(key, value);
      } else {
        throw std::invalid_argument("plan step " + std::to_string(index) + ": unknown parameter '" +
                                    key + "' (the plan knows target, object and height)");
      }
    }
    setOutput("next", index + 1);
    sendEvent("Step");
  }
};

}  // namespace PlanningSkillsGroup

SCC_STATECHART_PLUGIN(registry) {
  registry.add<PlanningSkillsGroup::NextPlanStep>("PlanningSkillsGroup", "NextPlanStep");
}
