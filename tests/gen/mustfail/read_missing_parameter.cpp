// Reading a parameter the XML does not declare is a compile error.
#include "Summarize.generated.h"

namespace StatisticsGroup {
class Summarize : public SummarizeGeneratedBase<Summarize> {
  void onEnter() override {
    (void)in.getvalues();
#ifdef SCC_MUST_FAIL
    (void)in.getnoSuchParameter();  // SCC_MUST_FAIL
#endif
  }
};
}  // namespace StatisticsGroup
