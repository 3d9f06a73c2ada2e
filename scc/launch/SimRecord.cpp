#include "scc/launch/SimRecord.h"

#include <cstdio>

namespace scc::launch {

namespace {

// A joint name as a CSV field (RFC 4180): quoted when it holds a comma or a quote.
std::string csvField(const std::string& name) {
  if (name.find_first_of(",\"\n") == std::string::npos) return name;
  std::string quoted = "\"";
  for (const char c : name)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + '"';
}

}  // namespace

std::unique_ptr<SimRecord> SimRecord::open(sim::World& world, const std::string& path,
                                           std::string& error) {
  std::ofstream out(path);
  if (!out) {
    error = "--sim-record: cannot write '" + path + "'";
    return nullptr;
  }
  out << 't';
  for (const std::string& joint : world.snapshot().layout->joints)
    out << ',' << csvField(joint);
  out << '\n';
  auto record = std::unique_ptr<SimRecord>(new SimRecord(world, std::move(out)));
  record->callback_ = world.onStep([r = record.get()](const sim::Snapshot& s) { r->write(s); });
  return record;
}

SimRecord::~SimRecord() {
  world_.removeOnStep(callback_);
  out_.flush();
}

void SimRecord::write(const sim::Snapshot& s) {
  if (s.step % kEverySteps != 0) return;
  // snprintf, not iostream formatting: one row per 10 ms must not slow the stepping thread.
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.3f", s.time);
  out_ << cell;
  for (const float angle : s.jointAngles) {
    std::snprintf(cell, sizeof cell, ",%.5f", double(angle));
    out_ << cell;
  }
  out_ << '\n';
}

}  // namespace scc::launch
