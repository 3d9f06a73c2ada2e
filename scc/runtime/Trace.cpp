#include "scc/runtime/Trace.h"

#include <nlohmann/json.hpp>

#include "scc/json/ValueCodec.h"
#include "scc/runtime/Instance.h"
#include "scc/runtime/Program.h"

namespace scc::runtime {
namespace {

// A user's exception text or a parameter may not be UTF-8; a record must still be written.
constexpr auto kReplaceBadUtf8 = nlohmann::json::error_handler_t::replace;

nlohmann::json parameters(const ParamTable& table, const ParamValues& values) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (values.values[k].isSet())
      j[table.params[k].name] = nlohmann::json::parse(json::encodePlainValue(values.values[k]));
  }
  return j;
}

}  // namespace

Trace::Trace(const std::string& path, const Program& program) : program_(program) {
  file_ = std::fopen(path.c_str(), "w");
}

Trace::Trace(const Program& program) : program_(program) {}

Trace::~Trace() {
  if (file_ != nullptr) std::fclose(file_);
}

double Trace::now() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
      .count();
}

Trace::Takers Trace::takers(std::string_view kind, std::string_view path) {
  Takers to;
  to.file = file_ != nullptr;
  to.tap = tap_ != nullptr && tap_->wantsRecord(kind, path);
  return to;
}

void Trace::write(const std::string& line, Takers who) {
  if (who.tap) tap_->record(line);
  if (!who.file) return;
  std::lock_guard lock(mutex_);
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fputc('\n', file_);
  std::fflush(file_);
}

void Trace::eventSent(const Event& e) {
  Takers who = takers("event.sent", e.source->path);
  if (!who) return;
  nlohmann::json j{{"t", now()},
                   {"kind", "event.sent"},
                   {"event", program_.eventName(e.id)},
                   {"from", e.source->path},
                   {"visit", e.generation}};
  if (!e.reason().empty()) j["reason"] = e.reason();
  if (!e.params().empty()) {
    nlohmann::json p = nlohmann::json::object();
    for (const auto& [name, value] : e.params())
      p[name] = nlohmann::json::parse(json::encodePlainValue(value));
    j["params"] = p;
  }
  write(j.dump(-1, ' ', false, kReplaceBadUtf8), who);
}

void Trace::eventProcessed(const Event& e, std::string_view parentPath) {
  Takers who = takers("event.processed", parentPath);
  if (!who) return;
  write(nlohmann::json{{"t", now()},
                       {"kind", "event.processed"},
                       {"event", program_.eventName(e.id)},
                       {"from", e.source->path},
                       {"visit", e.generation},
                       {"level", parentPath}}
            .dump(-1, ' ', false, kReplaceBadUtf8),
        who);
}

void Trace::eventDropped(const Event& e, std::string_view why) {
  Takers who = takers("event.dropped", e.source->path);
  if (!who) return;
  write(nlohmann::json{{"t", now()},
                       {"kind", "event.dropped"},
                       {"event", program_.eventName(e.id)},
                       {"from", e.source->path},
                       {"visit", e.generation},
                       {"why", why}}
            .dump(-1, ' ', false, kReplaceBadUtf8),
        who);
}

void Trace::stateEntered(const Instance& i) {
  if (tap_ != nullptr) tap_->entered(i.path);
  Takers who = takers("state.entered", i.path);
  if (!who) return;
  write(nlohmann::json{{"t", now()},
                       {"kind", "state.entered"},
                       {"state", i.path},
                       {"visit", i.generation.load()},
                       {"inputs", parameters(i.spec.inputs, i.inputs)}}
            .dump(-1, ' ', false, kReplaceBadUtf8),
        who);
}

void Trace::stateLeft(const Instance& i, bool broken) {
  if (tap_ != nullptr) tap_->left(i.path);
  Takers who = takers("state.left", i.path);
  if (!who) return;
  nlohmann::json j{{"t", now()},
                   {"kind", "state.left"},
                   {"state", i.path},
                   {"visit", i.generation.load()},
                   {"how", broken ? "break" : "exit"},
                   {"locals", parameters(i.spec.locals, i.locals)},
                   {"outputs", parameters(i.spec.outputs, i.outputs)}};
  if (timesStates()) {
    j["durationMs"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - i.enteredAt)
            .count();
  }
  write(j.dump(-1, ' ', false, kReplaceBadUtf8), who);
}

void Trace::transition(const Instance& parent, std::string_view from, std::string_view to,
                       const Event& e) {
  Takers who = takers("transition", parent.path);
  if (!who) return;
  write(nlohmann::json{{"t", now()},
                       {"kind", "transition"},
                       {"state", parent.path},
                       {"from", from},
                       {"to", to},
                       {"event", program_.eventName(e.id)}}
            .dump(-1, ' ', false, kReplaceBadUtf8),
        who);
}

void Trace::note(std::string_view kind, std::string_view path, std::string_view message) {
  Takers who = takers(kind, path);
  if (!who) return;
  write(nlohmann::json{{"t", now()}, {"kind", kind}, {"state", path}, {"message", message}}.dump(
            -1, ' ', false, kReplaceBadUtf8),
        who);
}

}  // namespace scc::runtime
