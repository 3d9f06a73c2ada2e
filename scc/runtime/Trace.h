#pragma once
// State disclosure: one JSON object per line for every event (sent, processed, dropped), state
// entered/left with its parameters, transition taken, and state durations.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>

#include "scc/runtime/Event.h"

namespace scc::runtime {

class Instance;
class Program;

class Trace {
 public:
  // Opens FILE for writing; nullopt-like failure is reported through ok().
  Trace(const std::string& path, const Program& program);
  ~Trace();
  Trace(const Trace&) = delete;
  Trace& operator=(const Trace&) = delete;
  [[nodiscard]] bool ok() const { return file_ != nullptr; }

  void eventSent(const Event& e);
  void eventProcessed(const Event& e, std::string_view parentPath);
  void eventDropped(const Event& e, std::string_view why);
  void stateEntered(const Instance& i);
  void stateLeft(const Instance& i, bool broken, double durationMs);
  void transition(const Instance& parent, std::string_view from, std::string_view to,
                  const Event& e);
  void note(std::string_view kind, std::string_view path, std::string_view message);

 private:
  void write(const std::string& line);
  [[nodiscard]] double now() const;

  const Program& program_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace scc::runtime
