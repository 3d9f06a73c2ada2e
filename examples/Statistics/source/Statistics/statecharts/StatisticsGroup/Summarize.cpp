#include "Summarize.h"

#include <algorithm>
#include <sstream>

namespace StatisticsGroup {

void Summarize::onEnter() {
  if (in.getvalues().empty()) emit<Empty>();
}

void Summarize::run() {
  std::vector<float> values = in.getvalues();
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
  out.setmean(mean);
  out.setmaximum(maximum);
  out.setsummary(summary.str());
  emit<Done>();
}

}  // namespace StatisticsGroup
