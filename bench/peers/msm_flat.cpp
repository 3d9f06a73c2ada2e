// Chart 2, the flat CD player of Boost.SML's simple benchmark, in Boost.MSM: 5 states,
// 12 transitions, every transition with an action that counts it. N events of the 11-event cycle
// of cd_player.h.
//   queued: each action enqueues the next event of the cycle (enqueue_event); the driver enqueues
//           the first and runs execute_queued_events().
//   direct: the driver loop calls process_event with each event of the cycle.
#include <boost/mpl/vector.hpp>
#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>

#include "cd_player.h"
#include "common.h"

namespace {

namespace msm = boost::msm;
namespace mpl = boost::mpl;
using msm::front::Row;

struct OpenClose {};
struct CdDetected {};
struct Play {};
struct Pause {};
struct EndPause {};
struct Stop {};

template <typename Target>
void send(Target& t, peers::Cd e) {
  switch (e) {
    case peers::Cd::OpenClose:
      t(OpenClose());
      break;
    case peers::Cd::CdDetected:
      t(CdDetected());
      break;
    case peers::Cd::Play:
      t(Play());
      break;
    case peers::Cd::Pause:
      t(Pause());
      break;
    case peers::Cd::EndPause:
      t(EndPause());
      break;
    case peers::Cd::Stop:
      t(Stop());
      break;
  }
}

struct Player_ : msm::front::state_machine_def<Player_> {
  struct Empty : msm::front::state<> {};
  struct Open : msm::front::state<> {};
  struct Stopped : msm::front::state<> {};
  struct Playing : msm::front::state<> {};
  struct Paused : msm::front::state<> {};
  using initial_state = Empty;

  // Every transition's action (SML's start_playback, open_drawer, ... do nothing in the
  // benchmark; here they count).
  struct Step {
    template <typename Event, typename Fsm, typename S, typename T>
    void operator()(const Event&, Fsm& fsm, S&, T&) {
      ++fsm.count;
      fsm.k = peers::nextInCycle(fsm.k);
      if (fsm.queued && fsm.count < fsm.n) {
        auto post = [&fsm](const auto& e) { fsm.enqueue_event(e); };
        send(post, peers::kCycle[fsm.k]);
      }
    }
  };
  // clang-format off
  struct transition_table : mpl::vector<
      Row<Empty,   OpenClose,  Open,    Step>,
      Row<Empty,   CdDetected, Stopped, Step>,
      Row<Open,    OpenClose,  Empty,   Step>,
      Row<Stopped, Play,       Playing, Step>,
      Row<Stopped, OpenClose,  Open,    Step>,
      Row<Stopped, Stop,       Stopped, Step>,
      Row<Playing, Stop,       Stopped, Step>,
      Row<Playing, Pause,      Paused,  Step>,
      Row<Playing, OpenClose,  Open,    Step>,
      Row<Paused,  EndPause,   Playing, Step>,
      Row<Paused,  Stop,       Stopped, Step>,
      Row<Paused,  OpenClose,  Open,    Step>> {};
  // clang-format on

  bool queued = false;
  int n = 0;
  long long count = 0;
  int k = 0;  // position of the event being processed in the cycle
};
using Player = msm::back::state_machine<Player_>;

}  // namespace

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"queued", "direct"});
  Player p;
  p.queued = a.mode == 0;
  p.n = a.n;
  auto t0 = peers::Clock::now();
  p.start();
  if (p.queued) {
    auto enqueue = [&p](const auto& e) { p.enqueue_event(e); };
    send(enqueue, peers::kCycle[0]);  // the actions enqueue the other n - 1
    p.execute_queued_events();
  } else {
    auto process = [&p](const auto& e) { p.process_event(e); };
    int k = 0;
    for (int i = 0; i < a.n; ++i) {
      send(process, peers::kCycle[k]);
      k = peers::nextInCycle(k);
    }
  }
  auto t1 = peers::Clock::now();
  return peers::report(a.n, p.count, t1 - t0);
}
