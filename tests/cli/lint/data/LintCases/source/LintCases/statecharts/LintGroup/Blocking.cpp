#include "Blocking.h"

#include <thread>

namespace LintGroup {

void Blocking::onBreak() {
  std::thread worker([] {});
  worker.join();
}

}  // namespace LintGroup
