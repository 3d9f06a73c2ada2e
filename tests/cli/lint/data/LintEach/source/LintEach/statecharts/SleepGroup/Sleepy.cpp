#include "Sleepy.h"

#include <unistd.h>

#include <chrono>
#include <thread>

namespace SleepGroup {

void Sleepy::onEnter() {
  ::usleep(1000);
  emit<Done>();
}

void Sleepy::onExit() {
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

void Sleepy::onBreak() {
  std::this_thread::sleep_until(std::chrono::steady_clock::now() + std::chrono::seconds(1));
}

}  // namespace SleepGroup
