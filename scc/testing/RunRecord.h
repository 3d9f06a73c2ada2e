#pragma once
// What a finished `scc run` left behind for scc test: its result file (--result, scc-run(1)
// RESULT) and its trace (--trace, TRACE), read into what the expectations are checked against.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace scc::testing {

struct RunRecord {
  // From the result file; absent when scc run wrote none (it could not start the chart, it
  // crashed or it was killed).
  struct Result {
    std::string outcome;  // finished | failed | timedOut | stopped
    std::string endState;
    std::string event;
    std::string reason;
    std::map<std::string, std::string> outputs;  // name -> the value as JSON (plain encoding)
    double durationMs = 0;
    // With a simulated robot ("sim"): where the movable objects and the joints ended.
    bool simulated = false;
    std::map<std::string, std::array<double, 3>> objects;  // mm
    std::map<std::string, double> joints;                  // rad, mm for prismatic joints
  };
  std::optional<Result> result;
  std::string resultError;  // why the result file could not be read, when it exists

  // From the trace, in order.
  std::vector<std::string> traceLines;
  std::map<std::string, long> entries;  // state path -> how many times it was entered
  // The states active when the run ended (leaves only, in the order they were entered): those
  // entered and not left, and those broken in the end (a timeout or a stop breaks every active
  // state, leaf first, up to the top state).
  std::vector<std::string> activeAtEnd;
};

// Reads the two files; a missing trace leaves the trace's parts empty.
RunRecord readRunRecord(const std::filesystem::path& result, const std::filesystem::path& trace);

// The number of entries of `pattern` in `record`: a path ("Main/Sub/Leaf", relative to the top
// state or starting with its name) counts that state's entries, a name without '/' those of
// every state of that name.
long countEntries(const RunRecord& record, const std::string& topState, const std::string& pattern);

}  // namespace scc::testing
