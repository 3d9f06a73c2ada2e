#include "scc/runtime/UserState.h"

#include <stdexcept>

#include "scc/runtime/Dispatch.h"
#include "scc/runtime/Instance.h"
#include "scc/runtime/Statechart.h"

namespace scc::runtime {
namespace {

const ParamTable& tableOf(const Instance& i, int table) {
  switch (table) {
    case 0:
      return i.spec.inputs;
    case 1:
      return i.spec.locals;
    default:
      return i.spec.outputs;
  }
}

const char* tableName(int table) {
  switch (table) {
    case 0:
      return "input";
    case 1:
      return "local parameter";
    default:
      return "output";
  }
}

}  // namespace

UserState::~UserState() = default;

const std::string& UserState::getStateName() const {
  return instance_->spec.name;
}
const std::string& UserState::getGroupName() const {
  return instance_->spec.group->name;
}
const std::string& UserState::getStatePath() const {
  return instance_->path;
}

std::uint64_t UserState::currentVisit() const {
  const DispatchState& ds = dispatchState();
  if (ds.runInstance == instance_) return ds.runGeneration;
  return instance_->generation.load(std::memory_order_acquire);
}

std::uint32_t UserState::slotOf(Table table, std::string_view name) const {
  std::uint32_t slot = tableOf(*instance_, static_cast<int>(table)).find(name);
  if (slot == kNone) {
    throw std::invalid_argument("state '" + instance_->spec.name + "' has no " +
                                tableName(static_cast<int>(table)) + " '" + std::string(name) +
                                "'");
  }
  return slot;
}

Value UserState::read(Table table, std::uint32_t slot) const {
  std::unique_lock<std::mutex> lock;
  if (instance_->spec.hasRun) lock = std::unique_lock(instance_->paramMutex);
  const ParamValues& values = table == Table::Input   ? instance_->inputs
                              : table == Table::Local ? instance_->locals
                                                      : instance_->outputs;
  return values.values.at(slot);
}

bool UserState::isSet(Table table, std::uint32_t slot) const {
  return read(table, slot).isSet();
}

void UserState::write(Table table, std::uint32_t slot, Value value) {
  const ParamSpec& spec = tableOf(*instance_, static_cast<int>(table)).params.at(slot);
  if (value.isSet() && value.type() != spec.type) {
    throw TypeError("state '" + instance_->spec.name + "': " + tableName(static_cast<int>(table)) +
                    " '" + spec.name + "' is " + spec.type.docName() + ", cannot set it to a " +
                    value.type().docName());
  }
  std::unique_lock<std::mutex> lock;
  if (instance_->spec.hasRun) lock = std::unique_lock(instance_->paramMutex);
  // A run() of a visit that is over writes nothing: its results are ignored.
  const DispatchState& ds = dispatchState();
  if (ds.runInstance == instance_ && !instance_->isVisit(ds.runGeneration)) return;
  ParamValues& values = table == Table::Local ? instance_->locals : instance_->outputs;
  values.values[slot] = std::move(value);
}

Value UserState::getInput(std::string_view name) const {
  return read(Table::Input, slotOf(Table::Input, name));
}
bool UserState::isInputParameterSet(std::string_view name) const {
  return isSet(Table::Input, slotOf(Table::Input, name));
}
Value UserState::getLocal(std::string_view name) const {
  return read(Table::Local, slotOf(Table::Local, name));
}
bool UserState::isLocalParameterSet(std::string_view name) const {
  return isSet(Table::Local, slotOf(Table::Local, name));
}
void UserState::setLocal(std::string_view name, Value value) {
  write(Table::Local, slotOf(Table::Local, name), std::move(value));
}
Value UserState::getOutput(std::string_view name) const {
  return read(Table::Output, slotOf(Table::Output, name));
}
bool UserState::isOutputParameterSet(std::string_view name) const {
  return isSet(Table::Output, slotOf(Table::Output, name));
}
void UserState::setOutput(std::string_view name, Value value) {
  write(Table::Output, slotOf(Table::Output, name), std::move(value));
}

EventId UserState::eventId(std::string_view name) const {
  auto id = chart_->program().findEvent(name);
  if (!id) {
    throw std::invalid_argument("state '" + instance_->spec.name + "' sends event '" +
                                std::string(name) +
                                "', which no state of this statechart declares");
  }
  return *id;
}

void UserState::sendEventId(EventId event, EventParameters params) {
  Event e;
  e.id = event;
  e.source = instance_;
  e.generation = currentVisit();
  e.setParams(std::move(params));
  chart_->post(std::move(e));
}

void UserState::sendEvent(std::string_view event, EventParameters params) {
  sendEventId(eventId(event), std::move(params));
}

void UserState::fail(std::string reason) {
  Event e;
  e.id = kFailure;
  e.source = instance_;
  e.generation = currentVisit();
  e.setParams({{"reason", Value(reason)}});
  e.setReason("state '" + instance_->path + "': " + std::move(reason));
  chart_->post(std::move(e));
}

bool UserState::isRunningTaskStopped() const {
  return !instance_->isVisit(currentVisit());
}

void UserState::setTimeoutEvent(int ms, std::string_view event) {
  EventId id = eventId(event);
  Instance* i = instance_;
  Statechart* chart = chart_;
  std::uint64_t g = currentVisit();
  chart_->timers().schedule(std::chrono::milliseconds(ms), [chart, i, g, id] {
    if (!i->isVisit(g)) return;
    Event e;
    e.id = id;
    e.source = i;
    e.generation = g;
    chart->post(std::move(e));
  });
}

UserState::EventBuilder UserState::makeEvent(std::string_view event) const {
  EventBuilder b;
  b.id = eventId(event);
  return b;
}

void UserState::sendEvent(EventBuilder event) {
  sendEventId(event.id, std::move(event.params));
}

void UserState::installCondition(std::string_view event, const Term& condition) {
  chart_->installCondition(*instance_, currentVisit(), eventId(event), condition.expression());
}

StatechartContext& UserState::getContext() const {
  return chart_->context(*instance_->spec.group);
}

}  // namespace scc::runtime
