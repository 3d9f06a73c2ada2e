#include "Crash.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace SccUtility {

void Crash::onEnter() {
  mode_ = in.getmode();
  if (mode_ != "segfault" && mode_ != "abort" && mode_ != "exit") {
    throw std::invalid_argument("mode must be segfault, abort or exit, got '" + mode_ + "'");
  }
  afterMs_ = in.getafterMs();
}

void Crash::run() {
  auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(afterMs_);
  while (std::chrono::steady_clock::now() < until) {
    if (isRunningTaskStopped()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (mode_ == "segfault") std::raise(SIGSEGV);
  if (mode_ == "abort") std::abort();
  _exit(3);
}

}  // namespace SccUtility
