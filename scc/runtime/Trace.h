#pragma once
// State disclosure: one JSON object per line for every event (sent, processed, dropped), state
// entered/left with its parameters, transition taken, and state durations.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <string_view>

#include "scc/runtime/Event.h"
#include "scc/runtime/TraceTap.h"

namespace scc::runtime {

class Instance;
class Program;

class Trace {
 public:
  // Opens FILE for writing; nullopt-like failure is reported through ok().
  Trace(const std::string& path, const Program& program);
  // No file: the records go to the tap only (scc run --monitor without --trace).
  explicit Trace(const Program& program);
  ~Trace();
  Trace(const Trace&) = delete;
  Trace& operator=(const Trace&) = delete;
  [[nodiscard]] bool ok() const { return file_ != nullptr; }
  // A live view, told beside the file (TraceTap.h). Set before the run starts.
  void setTap(TraceTap* tap) { tap_ = tap; }
  [[nodiscard]] TraceTap* tap() const { return tap_; }

  void eventSent(const Event& e);
  void eventProcessed(const Event& e, std::string_view parentPath);
  void eventDropped(const Event& e, std::string_view why);
  void stateEntered(const Instance& i);
  // With its duration since stateEntered when timesStates().
  void stateLeft(const Instance& i, bool broken);
  // Whether states' durations are measured (for the file; a tap alone goes without).
  [[nodiscard]] bool timesStates() const { return file_ != nullptr; }
  void transition(const Instance& parent, std::string_view from, std::string_view to,
                  const Event& e);
  void note(std::string_view kind, std::string_view path, std::string_view message);

 private:
  // Which of the file and the tap take a record of `kind` for `path` now.
  struct Takers {
    bool file = false;
    bool tap = false;
    explicit operator bool() const { return file || tap; }
  };
  Takers takers(std::string_view kind, std::string_view path);
  void write(const std::string& line, Takers who);
  [[nodiscard]] double now() const;

  const Program& program_;
  std::FILE* file_ = nullptr;
  TraceTap* tap_ = nullptr;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace scc::runtime
