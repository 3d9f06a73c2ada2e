// Inputs are read-only: there is no setter for them.
#include "Summarize.generated.h"

namespace StatisticsGroup {
class Summarize : public SummarizeGeneratedBase<Summarize> {
  void onEnter() override {
    std::vector<float> v = in.getvalues();
#ifdef SCC_MUST_FAIL
    in.setvalues(v);  // SCC_MUST_FAIL
#endif
    (void)v;
  }
};
}  // namespace StatisticsGroup
