// The events of another state (here Describe's end event Success) cannot be emitted either.
#include "Describe.generated.h"
#include "Summarize.generated.h"

namespace StatisticsGroup {
class Summarize : public SummarizeGeneratedBase<Summarize> {
  void onEnter() override {
    emit<Empty>();
#ifdef SCC_MUST_FAIL
    emit<DescribeGeneratedBase<Summarize>::Success>();  // SCC_MUST_FAIL
#endif
  }
};
}  // namespace StatisticsGroup
