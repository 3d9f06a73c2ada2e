// Emitting an event the state does not declare is a compile error.
#include "Summarize.generated.h"

namespace StatisticsGroup {
struct Finished {
  static constexpr std::string_view name = "Finished";
};
class Summarize : public SummarizeGeneratedBase<Summarize> {
  void onEnter() override {
    emit<Done>();
#ifdef SCC_MUST_FAIL
    emit<Finished>();  // SCC_MUST_FAIL
#endif
  }
};
}  // namespace StatisticsGroup
