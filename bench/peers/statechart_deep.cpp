// Chart 3, three levels with data flow, in Boost.Statechart. Deep3 holds L1, which holds L2, which
// holds Leaf. Each level copies its input from its parent when it is entered (mapped down) and
// hands its output to its parent when it is left (mapped back up); Leaf's output is its input + 1.
// Next re-enters L1 (and so all three levels) with L1's last output as the new input, MaxReached
// leaves for Done, as scc's Deep3 does with its end states.
//   queued: Leaf's constructor posts Next or MaxReached.
//   direct: Leaf records which, and the driver loop calls process_event with it.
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

struct EvNext : sc::event<EvNext> {};
struct EvMaxReached : sc::event<EvMaxReached> {};

struct Deep3;
struct Machine : sc::state_machine<Machine, Deep3> {
  Machine(bool q, int m) : queued(q), max(m) {}
  bool queued;
  int max;
  bool pendingNext = false;  // direct: the event Leaf raised, for the driver
  long long count = -1;      // Deep3's output, set on MaxReached
};

struct L1;
struct Done;
struct Deep3 : sc::simple_state<Deep3, Machine, L1> {
  void finish(const EvMaxReached&) { outermost_context().count = value; }
  int value = 0;  // L1's input; L1's output is written back here when it is left
};

struct L2;
struct L1 : sc::state<L1, Deep3, L2> {
  using reactions = mpl::list<sc::transition<EvNext, L1>,
                              sc::transition<EvMaxReached, Done, Deep3, &Deep3::finish>>;
  explicit L1(my_context ctx) : my_base(ctx), in(context<Deep3>().value) {}
  void exit() { context<Deep3>().value = out; }
  int in;
  int out = 0;
};

struct Leaf;
struct L2 : sc::state<L2, L1, Leaf> {
  explicit L2(my_context ctx) : my_base(ctx), in(context<L1>().in) {}
  void exit() { context<L1>().out = out; }
  int in;
  int out = 0;
};

struct Leaf : sc::state<Leaf, L2> {
  explicit Leaf(my_context ctx) : my_base(ctx), out(context<L2>().in + 1) {
    Machine& m = outermost_context();
    if (m.queued) {
      if (out < m.max) {
        post_event(EvNext());
      } else {
        post_event(EvMaxReached());
      }
    } else {
      m.pendingNext = out < m.max;
    }
  }
  void exit() { context<L2>().out = out; }
  int out;
};

struct Done : sc::simple_state<Done, Deep3> {};

}  // namespace

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"queued", "direct"});
  Machine m(a.mode == 0, a.n);
  auto t0 = peers::Clock::now();
  m.initiate();  // queued: runs the whole loop
  if (!m.queued) {
    while (m.pendingNext)
      m.process_event(EvNext());
    m.process_event(EvMaxReached());
  }
  auto t1 = peers::Clock::now();
  bool done = m.state_downcast<const Done*>() != nullptr;
  return peers::report(a.n, done ? m.count : -1, t1 - t0);
}
