// User code of state Summarize (group StatisticsGroup): the statistics of a list.
#pragma once

#include "Summarize.generated.h"

namespace StatisticsGroup {

class Summarize : public SummarizeGeneratedBase<Summarize> {
 public:
  // Coordination only: decide at once when there is nothing to do.
  void onEnter() override;
  // The computation runs on a worker thread, with a stop check in its loop.
  void run() override;
};

}  // namespace StatisticsGroup
