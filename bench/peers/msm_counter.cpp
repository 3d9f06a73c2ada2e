// Chart 1, the counter loop, in Boost.MSM (back-end state_machine, front-end state_machine_def).
// CountTo holds Counter, which adds one to its input and re-enters itself on Continue while the
// result is below max, then leaves for Done on MaxReached. The value travels in the event, from
// the leaving Counter's output to the transition action that sets the next input.
//   queued: Counter's on_entry enqueues its event (enqueue_event); the driver runs
//           execute_queued_events(), and the events Counter enqueues meanwhile join the queue.
//   direct: Counter records its event and the driver loop calls process_event with it.
#include <boost/mpl/vector.hpp>
#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>

#include "common.h"

namespace {

namespace msm = boost::msm;
namespace mpl = boost::mpl;
using msm::front::Row;

struct Continue {
  int value;
};
struct MaxReached {
  int value;
};

struct CountTo_ : msm::front::state_machine_def<CountTo_> {
  struct Counter : msm::front::state<> {
    template <typename Event, typename Fsm>
    void on_entry(const Event&, Fsm& fsm) {
      int out = fsm.in + 1;
      if (fsm.queued) {
        if (out < fsm.max) {
          fsm.enqueue_event(Continue{out});
        } else {
          fsm.enqueue_event(MaxReached{out});
        }
      } else {
        fsm.pendingContinue = out < fsm.max;
        fsm.out = out;
      }
    }
  };
  struct Done : msm::front::state<> {};
  using initial_state = Counter;

  struct Map {
    template <typename Fsm, typename S, typename T>
    void operator()(const Continue& e, Fsm& fsm, S&, T&) {
      fsm.in = e.value;
    }
  };
  struct Finish {
    template <typename Fsm, typename S, typename T>
    void operator()(const MaxReached& e, Fsm& fsm, S&, T&) {
      fsm.count = e.value;
    }
  };
  struct transition_table
      : mpl::vector<Row<Counter, Continue, Counter, Map>, Row<Counter, MaxReached, Done, Finish>> {
  };

  bool queued = false;
  int max = 0;
  int in = 0;                    // Counter's input
  bool pendingContinue = false;  // direct: the event Counter raised, for the driver
  int out = 0;
  long long count = -1;  // CountTo's output, set on MaxReached
};
using CountTo = msm::back::state_machine<CountTo_>;

}  // namespace

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"queued", "direct"});
  CountTo m;
  m.queued = a.mode == 0;
  m.max = a.n;
  auto t0 = peers::Clock::now();
  m.start();
  if (m.queued) {
    m.execute_queued_events();
  } else {
    while (m.pendingContinue)
      m.process_event(Continue{m.out});
    m.process_event(MaxReached{m.out});
  }
  auto t1 = peers::Clock::now();
  bool done = m.current_state()[0] == 1;  // Done, the second state of the table
  return peers::report(a.n, done ? m.count : -1, t1 - t0);
}
