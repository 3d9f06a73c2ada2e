#pragma once
// What a live view of a run (scc run --monitor) is told, beside or instead of the trace file.
// Called on the chart's threads, so every call must return at once: a tap copies what it needs
// and never waits for a reader.
#include <string>
#include <string_view>
#include <vector>

namespace scc::runtime {

class TraceTap {
 public:
  virtual ~TraceTap() = default;
  // Every state entered and left, always: what is active must never be sampled away.
  virtual void entered(const std::string& path) = 0;
  virtual void left(const std::string& path) = 0;
  // Whether the tap takes the full record of this kind ("transition", "event.sent", ...) for
  // `path` now; the record (JSON with the parameters) is only built when the trace file or the
  // tap wants it, so a tap that samples keeps a fast chart fast.
  virtual bool wantsRecord(std::string_view kind, std::string_view path) = 0;
  // The record, one JSON object as in the trace file.
  virtual void record(std::string line) = 0;
  // What the visit of the remote (or dynamic) state at `path` has active in its own chart
  // ("Target/Sub", the visited state first), each time it changes; forgotten when `path` is
  // left.
  virtual void remoteActive(const std::string& path, std::vector<std::string> active) = 0;
};

}  // namespace scc::runtime
