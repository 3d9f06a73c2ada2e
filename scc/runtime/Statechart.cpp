#include "scc/runtime/Statechart.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "scc/runtime/Conversions.h"
#include "scc/runtime/Dispatch.h"
#include "scc/runtime/EntryHook.h"
#include "scc/runtime/StateLibrary.h"
#include "scc/runtime/Trace.h"
#include "scc/runtime/UserState.h"
#include "scc/runtime/VisitRunner.h"

namespace scc::runtime {

namespace {

double millisSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// Holds a level's process lock for the current thread (top-down acquisition only). A poster
// that finds the level locked leaves its event queued for the holder (see post()), so on
// release the holder defers a drain of a non-empty queue to its outermost call, which drains
// at depth 0 (start(), stop(), post()). Without it an event posted while the level was held
// here, not processed, would wait for the next post to that level, maybe for ever.
class LevelLock {
 public:
  LevelLock(Statechart& chart, Level& level, Instance* parent)
      : chart_(chart), level_(level), parent_(parent) {
    level_.processMutex.lock();
    ++dispatchState().depth;
  }
  ~LevelLock() {
    DispatchState& ds = dispatchState();
    --ds.depth;
    level_.processMutex.unlock();
    // As in post(): the poster stores the count, then tries the lock (LevelMutex.h).
    if (level_.queued.load(std::memory_order_seq_cst) != 0)
      ds.deferDrain(&chart_, &level_, parent_);
  }
  LevelLock(const LevelLock&) = delete;
  LevelLock& operator=(const LevelLock&) = delete;

 private:
  Statechart& chart_;
  Level& level_;
  Instance* parent_;
};

// Locks an instance's parameters when a run() thread may touch them.
class ParamGuard {
 public:
  [[gnu::always_inline]] explicit ParamGuard(Instance& i)
      : mutex_(i.spec.hasRun || i.remote.load(std::memory_order_relaxed) ? &i.paramMutex
                                                                         : nullptr) {
    if (mutex_ != nullptr) mutex_->lock();
  }
  ~ParamGuard() {
    if (mutex_ != nullptr) mutex_->unlock();
  }
  ParamGuard(const ParamGuard&) = delete;
  ParamGuard& operator=(const ParamGuard&) = delete;

 private:
  std::mutex* mutex_;
};

std::string typeMismatch(const std::string& state, const ParamSpec& p, const Value& v) {
  return "state '" + state + "': input '" + p.name + "' must be " + p.type.docName() + ", got " +
         (v.isSet() ? v.type().docName() : std::string("no value"));
}

}  // namespace

Statechart::Statechart(std::shared_ptr<const Program> program, const ComponentDirectory* components)
    : program_(std::move(program)), components_(components) {
  if (program_->top() == nullptr) throw std::invalid_argument("program has no top state");
  root_ = std::make_unique<Instance>(*program_->top(), nullptr, 0, program_->top()->name);
}

Statechart::~Statechart() {
  stop();
  timers_.shutdown();  // no timer callback may post once members start to go
  pool_.waitIdle(std::chrono::seconds(5));
  // A thread of someone else's (a remote visit's reply, a test) may have finished the run with
  // its post() and still be on its way out of the levels it processed: let it leave first.
  waitForThreadsInside(this);
}

StatechartContext& Statechart::context(const GroupRuntime& group) {
  std::lock_guard lock(contextsMutex_);
  for (auto& c : contexts_) {
    if (c->groupName() == group.name) return *c;
  }
  return *contexts_.emplace_back(std::make_unique<StatechartContext>(group, components_));
}

Level& Statechart::levelOf(const Instance& source) {
  return source.parent != nullptr ? *source.parent->level : top_;
}

// --- starting, waiting, stopping -------------------------------------------------------------

void Statechart::start(const std::vector<std::pair<std::string, Value>>& inputs) {
  started_ = std::chrono::steady_clock::now();
  {
    LevelLock lock(*this, top_, nullptr);
    Instance& r = *root_;
    r.nextInputs.reset();
    std::string error;
    for (const auto& [name, value] : inputs) {
      std::uint32_t slot = r.spec.inputs.find(name);
      if (slot == kNone) {
        error = "state '" + r.spec.name + "' has no input '" + name + "'";
        continue;
      }
      r.nextInputs.values[slot] = value;
    }
    enter(r, error);
  }
  drainPending();
}

bool Statechart::finished() const {
  std::lock_guard lock(resultMutex_);
  return result_.has_value();
}

RunResult Statechart::wait(std::optional<std::chrono::milliseconds> timeout) {
  {
    std::unique_lock lock(resultMutex_);
    auto done = [this] { return result_.has_value(); };
    if (timeout) {
      if (!resultChanged_.wait_for(lock, *timeout, done)) {
        lock.unlock();
        stop(RunResult::Outcome::TimedOut);
        lock.lock();
      }
    } else {
      resultChanged_.wait(lock, done);
    }
  }
  // Give run() threads that are still returning a moment; one that ignores
  // isRunningTaskStopped() does not hold up the result.
  pool_.waitIdle(std::chrono::seconds(2));
  std::lock_guard lock(resultMutex_);
  return *result_;
}

void Statechart::stop(RunResult::Outcome why) {
  // An entry held at a breakpoint keeps its level's lock, which the stop needs.
  if (entryHook_ != nullptr) entryHook_->release();
  DispatchState& ds = dispatchState();
  InsideChart inside(ds, this);  // for ~Statechart: it may drain below
  bool over = false;
  // A thread that processes a queue lets go of its level at the next event while a stop waits
  // for the locks: a state that re-enters itself from onEnter would otherwise hold them for ever.
  stopping_.fetch_add(1, std::memory_order_seq_cst);
  {
    LevelLock lock(*this, top_, nullptr);
    {
      std::lock_guard guard(resultMutex_);
      over = result_.has_value();
    }
    if (!over) {
      if (root_->active.load()) {
        leave(*root_, true);
        resetParameters(*root_);
      }
      RunResult r;
      r.outcome = why;
      r.reason = why == RunResult::Outcome::TimedOut ? "the run timed out" : "the run was stopped";
      r.durationMs = millisSince(started_);
      std::lock_guard guard(resultMutex_);
      result_ = std::move(r);
    }
  }
  stopping_.fetch_sub(1, std::memory_order_seq_cst);
  if (!over) {
    resultChanged_.notify_all();
    timers_.clear();
  }
  // The levels' locks may have deferred stale events (they are dropped now); a caller inside
  // post() drains them itself.
  if (ds.depth == 0) drainPending();
}

// --- posting and draining ---------------------------------------------------------------------

void Statechart::post(Event&& e) {
  DispatchState& ds = dispatchState();
  InsideChart inside(ds, this);  // for ~Statechart
  if (trace_ != nullptr) trace_->eventSent(e);
  Instance* parent = e.source->parent;
  Level& level = levelOf(*e.source);
  // This thread processes the level (an event raised from onEnter): queue it unlocked.
  if (level.processor.load(std::memory_order_relaxed) == &ds &&
      level.queued.load(std::memory_order_seq_cst) == 0) {
    level.own.push(std::move(e));
    return;
  }
  // Fast path: nothing is queued before this event and the level is free; process it here,
  // without a trip through the queue.
  if (ds.depth == 0 && level.queued.load(std::memory_order_seq_cst) == 0 &&
      level.processMutex.try_lock()) {
    ++ds.depth;
    level.processor.store(&ds, std::memory_order_relaxed);
    dispatch(level, parent, e);
    if (!level.own.empty() || level.queued.load(std::memory_order_seq_cst) != 0)
      processQueue(level, parent);
    level.processor.store(nullptr, std::memory_order_relaxed);
    --ds.depth;
    level.processMutex.unlock();
    if (level.queued.load(std::memory_order_seq_cst) != 0) drain(level, parent);
    if (!ds.pending.empty()) drainPending();
    return;
  }
  {
    std::lock_guard lock(level.queueMutex);
    level.queue.push(std::move(e));
    level.queued.store(static_cast<std::uint32_t>(level.queue.size()), std::memory_order_seq_cst);
  }
  ds.deferDrain(this, &level, parent);
  if (ds.depth == 0) drainPending();
}

void Statechart::drainPending() {
  DispatchState& ds = dispatchState();
  while (!ds.pending.empty()) {
    PendingDrain p = ds.pending.back();
    ds.pending.pop_back();
    p.chart->drain(*p.level, p.parent);
  }
}

inline __attribute__((always_inline)) void Statechart::dispatch(Level& level, Instance* parent,
                                                                Event& e) {
  if (parent != nullptr) {
    process(level, *parent, e);
  } else {
    processTop(e);
  }
}

void Statechart::processQueue(Level& level, Instance* parent) {
  while (!level.own.empty() || level.queued.load(std::memory_order_seq_cst) != 0) {
    if (stopping_.load(std::memory_order_relaxed) != 0) {
      handBackOwn(level);
      return;  // the stop drains what is left
    }
    Event e;
    if (!level.own.empty()) {
      e = level.own.pop();
    } else {
      std::lock_guard lock(level.queueMutex);
      if (level.queue.empty()) break;
      e = level.queue.pop();
      level.queued.store(static_cast<std::uint32_t>(level.queue.size()), std::memory_order_release);
    }
    dispatch(level, parent, e);
  }
}

void Statechart::handBackOwn(Level& level) {
  if (level.own.empty()) return;
  std::vector<Event> events;
  while (!level.own.empty())
    events.push_back(level.own.pop());
  std::lock_guard lock(level.queueMutex);
  for (auto it = events.rbegin(); it != events.rend(); ++it)
    level.queue.pushFront(std::move(*it));
  level.queued.store(static_cast<std::uint32_t>(level.queue.size()), std::memory_order_seq_cst);
}

void Statechart::drain(Level& level, Instance* parent) {
  while (true) {
    // A holder re-checks the queue after unlocking; the fence makes sure it sees our event.
    if (!level.processMutex.tryLockAfterPosting()) return;
    DispatchState& ds = dispatchState();
    ++ds.depth;
    level.processor.store(&ds, std::memory_order_relaxed);
    processQueue(level, parent);
    level.processor.store(nullptr, std::memory_order_relaxed);
    --ds.depth;
    level.processMutex.unlock();
    if (level.queued.load(std::memory_order_seq_cst) == 0 ||
        stopping_.load(std::memory_order_relaxed) != 0)
      return;  // else one arrived while we unlocked
  }
}

void Statechart::drop(Level& level, const Event& e, const char* why) {
  level.count(level.dropped);
  if (trace_ != nullptr) trace_->eventDropped(e, why);
}

namespace {
void sumCounters(const Instance& i, std::uint64_t& processed, std::uint64_t& dropped) {
  if (i.level) {
    processed += i.level->processed.load(std::memory_order_relaxed);
    dropped += i.level->dropped.load(std::memory_order_relaxed);
  }
  i.forEachChild([&](const Instance& c) { sumCounters(c, processed, dropped); });
}
}  // namespace

std::uint64_t Statechart::eventsProcessed() const {
  std::uint64_t processed = top_.processed.load(std::memory_order_relaxed);
  std::uint64_t dropped = 0;
  sumCounters(*root_, processed, dropped);
  return processed;
}

std::uint64_t Statechart::eventsDropped() const {
  std::uint64_t processed = 0;
  std::uint64_t dropped = top_.dropped.load(std::memory_order_relaxed);
  sumCounters(*root_, processed, dropped);
  return dropped;
}

// --- processing
// -----------------------------------------------------------------------------------

void Statechart::process(Level& level, Instance& parent, Event& e) {
  Instance& source = *e.source;
  if (!parent.active.load(std::memory_order_acquire) ||
      parent.activeChild != source.indexInParent || !source.isVisit(e.generation)) {
    drop(level, e, "the state it is for was left");
    return;
  }
  level.count(level.processed);
  if (trace_ != nullptr) trace_->eventProcessed(e, parent.path);
  const SubstateSpec& sub = parent.spec.substates[source.indexInParent];
  std::uint32_t t = sub.transitionFor(e.id);
  if (t == kNone) {
    if (e.id == kFailure) {
      unhandledFailure(parent, source, e);
    } else {
      drop(level, e, "no transition for this event");
    }
    return;
  }
  takeTransition(parent, source, parent.spec.transitions[t], e);
}

void Statechart::processTop(Event& e) {
  Instance& r = *root_;
  {
    std::lock_guard guard(resultMutex_);
    if (result_ || !r.isVisit(e.generation)) {
      drop(top_, e, "the run is over");
      return;
    }
  }
  top_.count(top_.processed);
  if (trace_ != nullptr) trace_->eventProcessed(e, "");
  leave(r, false);
  RunResult result;
  result.event = program_->eventName(e.id);
  result.endState = e.endState != kNone ? r.spec.substates[e.endState].name : result.event;
  result.outcome = e.id == kFailure ? RunResult::Outcome::Failed : RunResult::Outcome::Finished;
  result.reason = e.reason();
  if (result.reason.empty() && e.id == kFailure) {
    result.reason =
        "'" + r.path + "' reached its end state '" + result.endState + "', whose event is Failure";
  }
  for (std::size_t k = 0; k < r.spec.outputs.size(); ++k) {
    if (r.outputs.values[k].isSet())
      result.outputs.emplace_back(r.spec.outputs.params[k].name, r.outputs.values[k]);
  }
  result.durationMs = millisSince(started_);
  resetParameters(r);
  std::optional<RunResult> reported;
  if (onFinished_) reported = result;
  {
    std::lock_guard guard(resultMutex_);
    result_ = std::move(result);
  }
  resultChanged_.notify_all();
  if (reported) onFinished_(*reported);
}

void Statechart::unhandledFailure(Instance& parent, Instance& source, const Event& e) {
  // No transition handles the failure: the parent fails too (paper: Failure propagates).
  leave(source, false);
  resetParameters(source);
  parent.activeChild = kNone;
  std::string reason = e.reason().empty() ? "'" + source.path + "' failed" : e.reason();
  if (trace_ != nullptr) trace_->note("failure.propagated", parent.path, reason);
  Event up;
  up.id = kFailure;
  up.source = &parent;
  up.generation = parent.generation.load(std::memory_order_relaxed);
  up.setReason(std::move(reason));
  post(std::move(up));
}

// Only process() calls it, for every transition.
inline __attribute__((always_inline)) void Statechart::takeTransition(Instance& parent,
                                                                      Instance& source,
                                                                      const TransitionSpec& t,
                                                                      const Event& e) {
  if (t.betweenPlainLeaves && plainPath_) {
    plainLeafTransition(parent, source, t, e);
    return;
  }
  leave(source, false);
  std::string error;
  const SubstateSpec& target = parent.spec.substates[t.to];
  Instance* next = target.kind == SubstateKind::End ? nullptr : &parent.child(t.to);
  {
    ParamGuard parentGuard(parent);
    ParamGuard sourceGuard(source);  // a stale run() of the source may still write
    copy(t.toLocal, parent, &source, &e, parent.locals, error);
    copy(t.toOutput, parent, &source, &e, parent.outputs, error);
    if (next != nullptr) {
      // nextInputs is all unset here: enter() swaps it with inputs, which leaving resets.
      copy(t.intoTarget, parent, &source, &e, next->nextInputs, error);
    }
  }
  if (trace_ != nullptr)
    trace_->transition(parent, parent.spec.substates[t.from].name, target.name, e);
  if (target.kind == SubstateKind::End) {
    resetParameters(source);
    parent.activeChild = kNone;
    Event up;
    up.id = target.endEvent;
    up.source = &parent;
    up.generation = parent.generation.load(std::memory_order_relaxed);
    up.endState = t.to;
    if (!error.empty()) {
      up.id = kFailure;
      up.setReason(error);
    } else if (e.id == kFailure && !e.reason().empty()) {
      // A substate's failure was handled by ending here: say why, so that a composite skill
      // that fails reports what failed inside it, level by level.
      up.setReason("'" + parent.path + "' reached its end state '" + target.name +
                   "' after: " + e.reason());
    }
    post(std::move(up));
    return;
  }
  resetParameters(source);  // after the copies: a self-transition maps the source's outputs
  parent.activeChild = t.to;
  enter(*next, error, t.targetInputsProven);
}

// What leave(), the copies, resetParameters() and enter() come to for two plain leaves whose
// copies cannot fail, with no trace and no remote states: no phases, no checks, no guards for
// the leaves (neither has a run() thread), nothing to start.
inline __attribute__((always_inline)) void Statechart::plainLeafTransition(Instance& parent,
                                                                           Instance& source,
                                                                           const TransitionSpec& t,
                                                                           const Event& e) {
  source.active.store(false, std::memory_order_release);
  Instance& next = parent.child(t.to);
  {
    ParamGuard parentGuard(parent);
    copyProven(t.toLocal, parent, source, e, parent.locals);
    copyProven(t.toOutput, parent, source, e, parent.outputs);
    copyProven<true>(t.intoTarget, parent, source, e, next.nextInputs);
  }
  source.inputs.reset();
  if (source.spec.hasLocalsOrOutputs) {
    source.locals.reset();
    source.outputs.reset();
  }
  parent.activeChild = t.to;
  next.inputs.values.swap(next.nextInputs.values);
  if (next.spec.hasLocalOrOutputDefaults) {
    applyDefaults(next.spec.locals, next.locals);
    applyDefaults(next.spec.outputs, next.outputs);
  }
  next.generation.store(next.generation.load(std::memory_order_relaxed) + 1,
                        std::memory_order_release);
  next.active.store(true, std::memory_order_release);
}

bool Statechart::postToActiveSubstate(std::string_view name, EventParameters params) {
  auto id = program_->findEvent(name);
  Instance& r = *root_;
  if (!id || !r.level) return false;
  Event e;
  {
    LevelLock lock(*this, *r.level, &r);
    Instance* child = r.activeChildInstance();
    if (child != nullptr && r.active.load(std::memory_order_acquire)) {
      e.source = child;
      e.generation = child->generation.load(std::memory_order_acquire);
    }
  }
  if (e.source == nullptr) {
    if (dispatchState().depth == 0) drainPending();  // what the lock deferred
    return false;
  }
  e.id = *id;
  e.setParams(std::move(params));
  post(std::move(e));
  return true;
}

// --- entering and leaving
// -------------------------------------------------------------------------

// The common case, every input mapped with its own (non-container) type: one tight loop, inline
// in enter(); anything else takes checkInputs(), which also applies the defaults.
inline __attribute__((always_inline)) bool inputsAsMapped(const Instance& i) {
  // Raw pointers and a hoisted count: the compiler need not reload the tables per iteration.
  const ParamSpec* params = i.spec.inputs.params.data();
  const Value* values = i.inputs.values.data();
  const std::size_t n = i.spec.inputs.size();
  std::size_t k = 0;
  while (k < n && values[k].kind() == params[k].type.kind && !params[k].type.isContainer())
    ++k;
  return k == n;
}

void Statechart::enter(Instance& i, std::string& error, bool inputsProven) {
  if (entryHook_ != nullptr) entryHook_->beforeEnter(i);
  // Only the thread that holds the parent's level enters a state: a plain increment will do.
  std::uint64_t g = i.generation.load(std::memory_order_relaxed) + 1;
  const StateSpec& spec = i.spec;
  {
    ParamGuard guard(i);
    i.inputs.values.swap(i.nextInputs.values);
    if (!inputsProven && !(error.empty() && inputsAsMapped(i))) checkInputs(i, error);
    applyDefaults(spec.locals, i.locals);
    applyDefaults(spec.outputs, i.outputs);
  }
  i.activeChild = kNone;
  i.userEntered = false;
  // For the durations in the trace file (a tap alone does without: a clock read per state).
  if (trace_ != nullptr && trace_->timesStates()) i.enteredAt = std::chrono::steady_clock::now();
  i.generation.store(g, std::memory_order_release);
  i.active.store(true, std::memory_order_release);
  if (trace_ != nullptr) trace_->stateEntered(i);
  if (!error.empty()) {
    fail(i, g, std::move(error));
    return;
  }
  if (spec.plainLeaf && remote_ == nullptr) return;  // nothing else to start
  if (spec.dynamic) {
    enterDynamic(i, g);
    return;
  }
  if (remote_ != nullptr && i.parent != nullptr && remote_->isRemote(spec.group->name)) {
    enterRemote(i, g);
    return;
  }
  if (spec.factory != nullptr && !i.user) {
    i.user = spec.factory();
    i.user->instance_ = &i;
    i.user->chart_ = this;
  }
  if (i.user) {
    i.userEntered = true;
    // The inline accessors' view of this visit's values (GeneratedAccess.h); inputs were just
    // swapped in. A state with run() shares them with its thread: it goes through the lock.
    if (!spec.hasRun) {
      i.user->plain_ = {i.inputs.values.data(), i.locals.values.data(), i.outputs.values.data(),
                        spec.locals.params.data(), spec.outputs.params.data()};
    }
    try {
      i.user->onEnter();
    } catch (const std::exception& ex) {
      fail(i, g, "state '" + i.path + "' onEnter: " + ex.what());
      return;
    } catch (...) {
      fail(i, g, "state '" + i.path + "' onEnter threw an exception");
      return;
    }
  }
  if (spec.timeout) {
    EventId event = spec.timeout->first;
    timers_.schedule(std::chrono::milliseconds(spec.timeout->second),
                     [this, &i, g, event] { postForVisit(i, g, event); });
  }
  for (const ConditionSpec& c : spec.conditions) {
    std::string why = addCondition(i, g, c);
    if (!why.empty()) {
      fail(i, g, std::move(why));
      return;
    }
  }
  if (spec.hasSubstates()) enterChildren(i);
  if (spec.hasRun && i.user && i.isVisit(g)) startRun(i, g);
}

// A timeout or a condition fires for the visit that set it up; once that visit is over the
// event is not even queued (a later visit of the same instance has its own timer/condition).
void Statechart::postForVisit(Instance& i, std::uint64_t generation, EventId event) {
  if (!i.isVisit(generation)) return;
  Event e;
  e.id = event;
  e.source = &i;
  e.generation = generation;
  post(std::move(e));
}

std::string Statechart::addCondition(Instance& i, std::uint64_t g, const ConditionSpec& c) {
  if (conditions_ == nullptr) {
    return "state '" + i.path + "' installs the condition '" + c.expression +
           "', but no observers run (scc run starts them for a scenario or the robot components)";
  }
  EventId event = c.event;
  std::string why;
  ConditionOwner owner;
  owner.statePath = i.path;
  owner.parameter = [&i](std::string_view name) -> std::optional<Value> {
    if (std::uint32_t k = i.spec.inputs.find(name); k != kNone) return i.inputs.values[k];
    if (std::uint32_t k = i.spec.locals.find(name); k != kNone) return i.locals.values[k];
    return std::nullopt;
  };
  std::uint64_t handle =
      conditions_->install(c, owner, [this, &i, g, event] { postForVisit(i, g, event); }, why);
  if (handle == 0) return "state '" + i.path + "': condition '" + c.expression + "': " + why;
  std::lock_guard lock(i.conditionMutex);
  if (!i.isVisit(g)) {
    conditions_->remove(handle);  // installed from a run() whose visit just ended
    return {};
  }
  i.conditionHandles.push_back(handle);
  return {};
}

void Statechart::installCondition(Instance& i, std::uint64_t g, EventId event,
                                  const std::string& expression) {
  auto term = model::parseConditionTerm(expression);
  if (!term)
    throw std::invalid_argument("condition '" + expression +
                                "' does not parse: " + term.error().message);
  std::string why = addCondition(i, g, ConditionSpec{event, expression, std::move(*term)});
  if (!why.empty()) throw std::runtime_error(why);
}

void Statechart::enterChildren(Instance& i) {
  const StateSpec& spec = i.spec;
  Level& level = *i.level;
  {
    LevelLock lock(*this, level, &i);
    if (spec.start == kNone) return;
    const SubstateSpec& sub = spec.substates[spec.start];
    if (sub.kind == SubstateKind::End) {
      // The start state is an end state: this state ends at once.
      Event up;
      up.id = sub.endEvent;
      up.source = &i;
      up.generation = i.generation.load(std::memory_order_relaxed);
      up.endState = spec.start;
      post(std::move(up));
      return;
    }
    Instance& first = i.child(spec.start);
    std::string error;
    {
      ParamGuard guard(i);
      copy(spec.startCopies, i, nullptr, nullptr, first.nextInputs, error);
    }
    i.activeChild = spec.start;
    enter(first, error, spec.startInputsProven);
  }  // events the children raised while entering wait in the queue: the lock defers them
}

void Statechart::startRun(Instance& i, std::uint64_t g) {
  pool_.submit([this, &i, g] {
    DispatchState& ds = dispatchState();
    ds.runInstance = &i;
    ds.runGeneration = g;
    try {
      if (i.isVisit(g)) i.user->run();
    } catch (const std::exception& ex) {
      if (i.isVisit(g)) fail(i, g, "state '" + i.path + "' run: " + ex.what());
    } catch (...) {
      if (i.isVisit(g)) fail(i, g, "state '" + i.path + "' run threw an exception");
    }
    ds.runInstance = nullptr;
    ds.runGeneration = 0;
  });
}

void Statechart::leave(Instance& i, bool broken) {
  if (!i.active.load(std::memory_order_acquire)) return;
  // Leaf first: break the active substate (and its substates) before this state's own exit.
  if (i.level) {
    // Events a poster left queued meanwhile are stale now: the deferred drain drops and
    // counts them.
    LevelLock lock(*this, *i.level, &i);
    if (Instance* child = i.activeChildInstance()) {
      leave(*child, true);
      resetParameters(*child);
      i.activeChild = kNone;
    }
  }
  i.active.store(false, std::memory_order_release);  // run() sees isRunningTaskStopped()
  if (i.spec.plainLeaf && remote_ == nullptr) {      // no phases to run, no conditions to remove
    if (trace_ != nullptr) trace_->stateLeft(i, broken);
    return;
  }
  if (i.remote.load(std::memory_order_relaxed)) {
    // A remote visit that has not reported yet is broken there (its onBreak runs remotely).
    if (!i.remoteDone.load(std::memory_order_relaxed)) i.remoteVia->breakVisit(i.remoteHandle);
    i.remote.store(false, std::memory_order_relaxed);
    if (trace_ != nullptr) trace_->stateLeft(i, broken);
    return;
  }
  if (i.spec.hasRun) {
    // A run() may install conditions while the state is left; phases run on this thread.
    std::lock_guard lock(i.conditionMutex);
    removeConditions(i);
  } else if (!i.conditionHandles.empty()) {
    removeConditions(i);
  }
  if (i.user && i.userEntered) {
    i.userEntered = false;
    try {
      if (broken) {
        i.user->onBreak();
      } else {
        i.user->onExit();
      }
    } catch (const std::exception& ex) {
      if (trace_ != nullptr)
        trace_->note(broken ? "onBreak.exception" : "onExit.exception", i.path, ex.what());
    } catch (...) {
      if (trace_ != nullptr)
        trace_->note(broken ? "onBreak.exception" : "onExit.exception", i.path, "unknown");
    }
  }
  if (trace_ != nullptr) trace_->stateLeft(i, broken);
}

void Statechart::checkInputs(Instance& i, std::string& error) const {
  const StateSpec& spec = i.spec;
  const ParamSpec* params = spec.inputs.params.data();
  Value* values = i.inputs.values.data();
  const std::size_t n = spec.inputs.size();
  for (std::size_t k = 0; k < n; ++k) {
    const ParamSpec& p = params[k];
    Value& v = values[k];
    if (!v.isSet() && p.defaultValue) v = *p.defaultValue;
    if (!error.empty() || (spec.dynamic && p.optional)) continue;  // the target checks those
    if (!v.isSet()) {
      if (!p.optional) {
        error = "state '" + i.path + "': required input '" + p.name + "' (" + p.type.docName() +
                ") has no value: it is not mapped and has no default for profile '" +
                program_->profile() + "'";
      }
    } else if (v.kind() != p.type.kind || (p.type.isContainer() && v.type() != p.type)) {
      error = typeMismatch(i.path, p, v);
    }
  }
}

inline __attribute__((always_inline)) void Statechart::applyDefaults(const ParamTable& table,
                                                                     ParamValues& values) {
  const ParamSpec* params = table.params.data();
  Value* v = values.values.data();
  for (std::size_t k = 0, n = table.size(); k < n; ++k) {
    if (params[k].defaultValue) v[k] = *params[k].defaultValue;
  }
}

void Statechart::removeConditions(Instance& i) {
  for (std::uint64_t handle : i.conditionHandles)
    conditions_->remove(handle);
  i.conditionHandles.clear();
}

inline __attribute__((always_inline)) void Statechart::resetParameters(Instance& i) {
  ParamGuard guard(i);
  i.inputs.reset();
  i.locals.reset();
  i.outputs.reset();
}

void Statechart::fail(Instance& i, std::uint64_t g, std::string reason) {
  Event e;
  e.id = kFailure;
  e.source = &i;
  e.generation = g;
  e.setReason(std::move(reason));
  post(std::move(e));
}

// --- parameter copies --------------------------------------------------------------------------

// Both are on the path of every transition: inlined into copy() and its callers.
inline __attribute__((always_inline)) const Value* Statechart::sourceValue(const Copy& c,
                                                                           Instance& parent,
                                                                           Instance* source,
                                                                           const Event* e) const {
  switch (c.source) {
    case CopySource::ParentInput:
      return &parent.inputs.values[c.from];
    case CopySource::ParentLocal:
      return &parent.locals.values[c.from];
    case CopySource::SourceOutput:
      return source != nullptr ? &source->outputs.values[c.from] : nullptr;
    case CopySource::Constant:
      return &program_->constant(c.from);
    case CopySource::EventParam:
      if (e != nullptr) {
        const std::string& name = program_->name(c.from);
        for (const auto& [n, v] : e->params()) {
          if (n == name) return &v;
        }
      }
      return nullptr;
    case CopySource::DataField:
      return nullptr;  // read by copySlow()
  }
  return nullptr;
}

inline void Statechart::copy(const std::vector<Copy>& copies, Instance& parent, Instance* source,
                             const Event* e, ParamValues& target, std::string& error) {
  // The common copies (a parameter to a parameter) stay in this loop; datafields and
  // conversions build temporaries and messages, so they go to copySlow().
  for (const Copy& c : copies) {
    if (c.convert || c.source == CopySource::DataField) {
      copySlow(c, parent, source, e, target, error);
      continue;
    }
    const Value* from = sourceValue(c, parent, source, e);
    // Unset sources leave the target unset. Types are checked where the value arrives:
    // entering the target checks its inputs.
    if (from == nullptr || !from->isSet()) continue;
    target.values[c.to].assign(*from);
  }
}

// copy() for copies that cannot fail (no conversion, no datafield): no error to collect, no
// slow path to test for, and the sources' tables are read once (writing a value's tag, a char,
// would make the compiler reload them for every copy).
template <bool kProven>
inline void Statechart::copyProven(const std::vector<Copy>& copies, Instance& parent,
                                   Instance& source, const Event& e, ParamValues& target) {
  if (copies.empty()) return;
  static_assert(static_cast<int>(CopySource::ParentInput) == 0 &&
                static_cast<int>(CopySource::ParentLocal) == 1 &&
                static_cast<int>(CopySource::SourceOutput) == 2);
  const Value* const tables[] = {parent.inputs.values.data(), parent.locals.values.data(),
                                 source.outputs.values.data()};
  Value* out = target.values.data();
  for (const Copy& c : copies) {
    const Value* from = nullptr;
    if (c.source <= CopySource::SourceOutput) [[likely]] {
      from = tables[static_cast<int>(c.source)] + c.from;
    } else {
      from = sourceValue(c, parent, &source, &e);
    }
    if constexpr (kProven) {
      // Proven (targetInputsProven): the source is set and of the input's own type, the
      // target's slot is unset (leaving resets it).
      out[c.to].assignToUnset(*from);
    } else {
      if (from == nullptr || !from->isSet()) continue;
      out[c.to].assign(*from);
    }
  }
}

void Statechart::copySlow(const Copy& c, Instance& parent, Instance* source, const Event* e,
                          ParamValues& target, std::string& error) {
  const Value* from = nullptr;
  std::optional<Value> owned;
  if (c.source == CopySource::DataField) {
    if (datafields_ != nullptr) owned = datafields_->read(program_->name(c.from));
    if (owned) {
      from = &*owned;
    } else if (error.empty()) {
      error = "datafield '" + program_->name(c.from) + "' is not available";
    }
  } else {
    from = sourceValue(c, parent, source, e);
  }
  if (from == nullptr || !from->isSet()) return;
  if (c.convert) {
    std::optional<Value> converted = convertValue(*c.convert, *from);
    if (!converted) {
      if (error.empty()) {
        error = "cannot convert " + from->type().docName() + " with '" +
                std::string(model::knownConversions()[static_cast<std::size_t>(*c.convert)].name) +
                "'";
      }
      return;
    }
    target.values[c.to] = std::move(*converted);
    return;
  }
  target.values[c.to] = *from;
}

}  // namespace scc::runtime
