#include "scc/testing/RunRecord.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace scc::testing {
namespace fs = std::filesystem;

namespace {

std::string text(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::optional<RunRecord::Result> readResult(const fs::path& path, std::string& error) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = "the result file of the run is not JSON";
    return std::nullopt;
  }
  RunRecord::Result r;
  r.outcome = text(j, "outcome");
  r.endState = text(j, "endState");
  r.event = text(j, "event");
  r.reason = text(j, "reason");
  if (auto it = j.find("outputs"); it != j.end() && it->is_object()) {
    for (const auto& [name, value] : it->items())
      r.outputs.emplace(name, value.dump());
  }
  if (auto it = j.find("durationMs"); it != j.end() && it->is_number())
    r.durationMs = it->get<double>();
  if (auto sim = j.find("sim"); sim != j.end() && sim->is_object()) {
    r.simulated = true;
    auto number = [](const nlohmann::json& o, const char* key) {
      auto it = o.find(key);
      return it != o.end() && it->is_number() ? it->get<double>() : 0.0;
    };
    if (auto it = sim->find("objects"); it != sim->end() && it->is_object()) {
      for (const auto& [name, p] : it->items())
        r.objects[name] = {number(p, "x"), number(p, "y"), number(p, "z")};
    }
    if (auto it = sim->find("joints"); it != sim->end() && it->is_object()) {
      for (const auto& [name, angle] : it->items()) {
        if (angle.is_number()) r.joints[name] = angle.get<double>();
      }
    }
  }
  return r;
}

// A state is a leaf of the active set when no other active state lies below it.
std::vector<std::string> leaves(const std::vector<std::string>& active) {
  std::vector<std::string> out;
  for (const std::string& s : active) {
    bool inner = std::any_of(active.begin(), active.end(), [&](const std::string& o) {
      return o.size() > s.size() && o.compare(0, s.size(), s) == 0 && o[s.size()] == '/';
    });
    if (!inner) out.push_back(s);
  }
  return out;
}

void readTrace(const fs::path& path, RunRecord& record) {
  std::ifstream in(path);
  if (!in) return;
  std::vector<std::string> open;       // entered and not left, in entry order
  std::vector<std::string> brokenEnd;  // broken since the last thing that was not a break
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    record.traceLines.push_back(line);
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_object()) continue;  // a line cut short by a kill
    std::string kind = text(j, "kind");
    std::string state = text(j, "state");
    if (kind == "state.entered") {
      ++record.entries[state];
      open.push_back(state);
      brokenEnd.clear();
    } else if (kind == "state.left") {
      if (auto it = std::find(open.begin(), open.end(), state); it != open.end()) open.erase(it);
      if (text(j, "how") == "break") {
        brokenEnd.insert(brokenEnd.begin(), state);  // leaf first: the outer ones come later
      } else {
        brokenEnd.clear();
      }
    } else if (kind == "transition") {
      brokenEnd.clear();
    }
  }
  // A top state that was broken: the run timed out or was stopped, and what it broke last was
  // what was active then. Breaks of substates on a transition are followed by that transition.
  std::vector<std::string> active = open;
  for (const std::string& s : brokenEnd) {
    if (std::find(active.begin(), active.end(), s) == active.end()) active.push_back(s);
  }
  record.activeAtEnd = leaves(active);
}

}  // namespace

RunRecord readRunRecord(const fs::path& result, const fs::path& trace) {
  RunRecord record;
  record.result = readResult(result, record.resultError);
  readTrace(trace, record);
  return record;
}

long countEntries(const RunRecord& record, const std::string& topState,
                  const std::string& pattern) {
  if (pattern.find('/') == std::string::npos) {
    long n = 0;
    for (const auto& [path, count] : record.entries) {
      std::size_t slash = path.rfind('/');
      std::string_view last = slash == std::string::npos ? std::string_view(path)
                                                         : std::string_view(path).substr(slash + 1);
      if (last == pattern) n += count;
    }
    return n;
  }
  std::string path = pattern.compare(0, topState.size() + 1, topState + "/") == 0
                         ? pattern
                         : topState + "/" + pattern;
  auto it = record.entries.find(path);
  return it == record.entries.end() ? 0 : it->second;
}

}  // namespace scc::testing
