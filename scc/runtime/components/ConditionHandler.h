#pragma once
// The condition handler as user code names it (getConditionHandler()): ArmarX's component that
// installs conditions on observers. States install their conditions through
// installConditionFor*() (UserState.h); the handler of the observers' process is
// runtime::LocalConditionHandler (scc/runtime/observers/), and over Ice wire::ConditionHandler
// (scc/wire/Conditions.ice).
namespace scc::components {

class ConditionHandler {
 public:
  virtual ~ConditionHandler() = default;
};

}  // namespace scc::components
