// Assigning a string to a float output is a compile error.
#include "Summarize.generated.h"

namespace StatisticsGroup {
class Summarize : public SummarizeGeneratedBase<Summarize> {
  void onEnter() override {
    out.setmean(1.5F);
#ifdef SCC_MUST_FAIL
    out.setmean(std::string("1.5"));  // SCC_MUST_FAIL
#endif
  }
};
}  // namespace StatisticsGroup
