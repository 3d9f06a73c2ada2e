#include "Blocking.h"

#include <condition_variable>
#include <cstdlib>
#include <future>
#include <mutex>
#include <thread>

namespace BlockingWaitGroup {

void Blocking::onEnter() {
  std::future<int> answer = std::async(std::launch::async, [] { return 42; });
  out.setresult(answer.get());
  emit<Done>();
}

void Blocking::onExit() {
  std::mutex mutex;
  std::condition_variable ready;
  std::unique_lock lock(mutex);
  ready.wait_for(lock, std::chrono::seconds(1));
}

void Blocking::onBreak() {
  std::thread worker([] {});
  worker.join();
  out.setresult(std::system("true"));
}

}  // namespace BlockingWaitGroup
