#include "Sleepy.h"

#include <chrono>
#include <thread>

namespace LintGroup {

void Sleepy::onExit() { std::this_thread::sleep_for(std::chrono::milliseconds(500)); }

}  // namespace LintGroup
