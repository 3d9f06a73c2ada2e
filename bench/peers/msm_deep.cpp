// Chart 3, three levels with data flow, in Boost.MSM: Deep3 holds the submachine L1, which holds
// the submachine L2, which holds Leaf. Each level copies its input from its parent in on_entry
// (mapped down) and hands its output to its parent in on_exit (mapped back up); Leaf's output is
// its input + 1. Next re-enters L1 (and so all three levels) with L1's last output as the new
// input, MaxReached leaves for Done, as scc's Deep3 does with its end states.
//   queued: Leaf's on_entry enqueues Next or MaxReached in the top machine, whose transitions
//           they are (through a pointer that main() sets in L2).
//   direct: Leaf records which, and the driver loop calls process_event with it.
#include <boost/mpl/vector.hpp>
#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>

#include "common.h"

namespace {

namespace msm = boost::msm;
namespace mpl = boost::mpl;
using msm::front::none;
using msm::front::Row;

struct Next {};
struct MaxReached {};

struct Deep3_;
using Deep3 = msm::back::state_machine<Deep3_>;

struct Leaf : msm::front::state<> {
  template <typename Event, typename Fsm>
  void on_entry(const Event&, Fsm& l2);  // after Deep3_, whose members it uses
  template <typename Event, typename Fsm>
  void on_exit(const Event&, Fsm& l2) {
    l2.out = out;
  }
  int out = 0;
};

struct L2_ : msm::front::state_machine_def<L2_> {
  template <typename Event, typename Fsm>
  void on_entry(const Event&, Fsm& l1) {
    in = l1.in;
  }
  template <typename Event, typename Fsm>
  void on_exit(const Event&, Fsm& l1) {
    l1.out = out;
  }
  using initial_state = Leaf;
  struct transition_table : mpl::vector<> {};
  int in = 0;
  int out = 0;
  Deep3* top = nullptr;  // where Leaf's events go
};
using L2 = msm::back::state_machine<L2_>;

struct L1_ : msm::front::state_machine_def<L1_> {
  template <typename Event, typename Fsm>
  void on_entry(const Event&, Fsm& deep3) {
    in = deep3.value;
  }
  template <typename Event, typename Fsm>
  void on_exit(const Event&, Fsm& deep3) {
    deep3.value = out;
  }
  using initial_state = L2;
  struct transition_table : mpl::vector<> {};
  int in = 0;
  int out = 0;
};
using L1 = msm::back::state_machine<L1_>;

struct Deep3_ : msm::front::state_machine_def<Deep3_> {
  struct Done : msm::front::state<> {};
  using initial_state = L1;
  struct Finish {
    template <typename Fsm, typename S, typename T>
    void operator()(const MaxReached&, Fsm& fsm, S&, T&) {
      fsm.count = fsm.value;
    }
  };
  struct transition_table
      : mpl::vector<Row<L1, Next, L1, none>, Row<L1, MaxReached, Done, Finish>> {};

  bool queued = false;
  int max = 0;
  int value = 0;             // L1's input; L1's output is written back here when it is left
  bool pendingNext = false;  // direct: the event Leaf raised, for the driver
  long long count = -1;      // Deep3's output, set on MaxReached
};

template <typename Event, typename Fsm>
void Leaf::on_entry(const Event&, Fsm& l2) {
  out = l2.in + 1;
  Deep3& top = *l2.top;
  if (top.queued) {
    if (out < top.max) {
      top.enqueue_event(Next{});
    } else {
      top.enqueue_event(MaxReached{});
    }
  } else {
    top.pendingNext = out < top.max;
  }
}

}  // namespace

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"queued", "direct"});
  Deep3 m;
  m.queued = a.mode == 0;
  m.max = a.n;
  m.get_state<L1&>().get_state<L2&>().top = &m;
  auto t0 = peers::Clock::now();
  m.start();
  if (m.queued) {
    m.execute_queued_events();
  } else {
    while (m.pendingNext)
      m.process_event(Next{});
    m.process_event(MaxReached{});
  }
  auto t1 = peers::Clock::now();
  bool done = m.current_state()[0] == 1;  // Done, the second state of the table
  return peers::report(a.n, done ? m.count : -1, t1 - t0);
}
