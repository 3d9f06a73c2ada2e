// Chart 2, the flat CD player of Boost.SML's simple benchmark, in Boost.Statechart: 5 states,
// 12 transitions, every transition with an action that counts it. N events of the 11-event cycle
// of cd_player.h.
//   queued: each action posts the next event of the cycle (post_event); the driver sends the first.
//   direct: the driver loop calls process_event with each event of the cycle.
#include <boost/mpl/list.hpp>
#include <boost/statechart/event.hpp>
#include <boost/statechart/simple_state.hpp>
#include <boost/statechart/state_machine.hpp>
#include <boost/statechart/transition.hpp>

#include "cd_player.h"
#include "common.h"

namespace {

namespace sc = boost::statechart;
namespace mpl = boost::mpl;

struct OpenClose : sc::event<OpenClose> {};
struct CdDetected : sc::event<CdDetected> {};
struct Play : sc::event<Play> {};
struct Pause : sc::event<Pause> {};
struct EndPause : sc::event<EndPause> {};
struct Stop : sc::event<Stop> {};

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

struct Empty;
struct Player : sc::state_machine<Player, Empty> {
  Player(bool q, int n) : queued(q), n(n) {}
  // Every transition's action (SML's start_playback, open_drawer, ... do nothing in the
  // benchmark; here they count).
  template <typename E>
  void step(const E&) {
    ++count;
    k = peers::nextInCycle(k);
    if (queued && count < n) {
      auto post = [this](const auto& e) { post_event(e); };
      send(post, peers::kCycle[k]);
    }
  }
  bool queued;
  int n;
  long long count = 0;
  int k = 0;  // position of the event being processed in the cycle
};

struct Open;
struct Stopped;
struct Playing;
struct Paused;
struct Empty : sc::simple_state<Empty, Player> {
  using reactions =
      mpl::list<sc::transition<OpenClose, Open, Player, &Player::step<OpenClose>>,
                sc::transition<CdDetected, Stopped, Player, &Player::step<CdDetected>>>;
};
struct Open : sc::simple_state<Open, Player> {
  using reactions = sc::transition<OpenClose, Empty, Player, &Player::step<OpenClose>>;
};
struct Stopped : sc::simple_state<Stopped, Player> {
  using reactions = mpl::list<sc::transition<Play, Playing, Player, &Player::step<Play>>,
                              sc::transition<OpenClose, Open, Player, &Player::step<OpenClose>>,
                              sc::transition<Stop, Stopped, Player, &Player::step<Stop>>>;
};
struct Playing : sc::simple_state<Playing, Player> {
  using reactions = mpl::list<sc::transition<Stop, Stopped, Player, &Player::step<Stop>>,
                              sc::transition<Pause, Paused, Player, &Player::step<Pause>>,
                              sc::transition<OpenClose, Open, Player, &Player::step<OpenClose>>>;
};
struct Paused : sc::simple_state<Paused, Player> {
  using reactions = mpl::list<sc::transition<EndPause, Playing, Player, &Player::step<EndPause>>,
                              sc::transition<Stop, Stopped, Player, &Player::step<Stop>>,
                              sc::transition<OpenClose, Open, Player, &Player::step<OpenClose>>>;
};

}  // namespace

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"queued", "direct"});
  Player p(a.mode == 0, a.n);
  auto process = [&p](const auto& e) { p.process_event(e); };
  auto t0 = peers::Clock::now();
  p.initiate();
  if (p.queued) {
    send(process, peers::kCycle[0]);  // the actions post the other n - 1
  } else {
    int k = 0;
    for (int i = 0; i < a.n; ++i) {
      send(process, peers::kCycle[k]);
      k = peers::nextInCycle(k);
    }
  }
  auto t1 = peers::Clock::now();
  return peers::report(a.n, p.count, t1 - t0);
}
