// Chart 1, the counter loop, in Boost.Statechart. CountTo holds Counter, which adds one to its
// input and re-enters itself on Continue while the result is below max, then leaves for Done on
// MaxReached. The value travels as scc maps it: in the event, from the leaving Counter's output to
// the transition action that sets the next Counter's input.
//   queued: Counter's constructor posts its event (post_event, processed after the reaction).
//   direct: Counter records its event and the driver loop calls process_event with it.
#include <boost/mpl/list.hpp>
#include <boost/statechart/event.hpp>
#include <boost/statechart/simple_state.hpp>
#include <boost/statechart/state.hpp>
#include <boost/statechart/state_machine.hpp>
#include <boost/statechart/transition.hpp>

#include "common.h"

namespace {

namespace sc = boost::statechart;
namespace mpl = boost::mpl;

struct EvContinue : sc::event<EvContinue> {
  explicit EvContinue(int v) : value(v) {}
  int value;
};
struct EvMaxReached : sc::event<EvMaxReached> {
  explicit EvMaxReached(int v) : value(v) {}
  int value;
};

struct CountTo;
struct Machine : sc::state_machine<Machine, CountTo> {
  Machine(bool q, int m) : queued(q), max(m) {}
  bool queued;
  int max;
  bool pendingContinue = false;  // direct: the event Counter raised, for the driver
  int out = 0;
  long long count = -1;  // CountTo's output, set on MaxReached
};

struct Counter;
struct Done;
struct CountTo : sc::simple_state<CountTo, Machine, Counter> {
  void map(const EvContinue& e) { in = e.value; }
  void finish(const EvMaxReached& e) { outermost_context().count = e.value; }
  int in = 0;  // Counter's input
};

struct Counter : sc::state<Counter, CountTo> {
  using reactions = mpl::list<sc::transition<EvContinue, Counter, CountTo, &CountTo::map>,
                              sc::transition<EvMaxReached, Done, CountTo, &CountTo::finish>>;
  explicit Counter(my_context ctx) : my_base(ctx) {
    Machine& m = outermost_context();
    int out = context<CountTo>().in + 1;
    if (m.queued) {
      if (out < m.max) {
        post_event(EvContinue(out));
      } else {
        post_event(EvMaxReached(out));
      }
    } else {
      m.pendingContinue = out < m.max;
      m.out = out;
    }
  }
};

struct Done : sc::simple_state<Done, CountTo> {};

}  // namespace

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"queued", "direct"});
  Machine m(a.mode == 0, a.n);
  auto t0 = peers::Clock::now();
  m.initiate();  // queued: runs the whole loop, initiate() processes the posted events
  if (!m.queued) {
    while (m.pendingContinue)
      m.process_event(EvContinue(m.out));
    m.process_event(EvMaxReached(m.out));
  }
  auto t1 = peers::Clock::now();
  bool done = m.state_downcast<const Done*>() != nullptr;
  return peers::report(a.n, done ? m.count : -1, t1 - t0);
}
