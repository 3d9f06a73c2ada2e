// Simulation benchmarks, run by hand: scc_sim_bench [ROUNDS]
//  (a) real-time factor of the ARMAR-like robot at 1 kHz on one core: the world with the
//      robot's observers (as scc run builds it) stepped on this thread, standing still and with
//      both arms moving between two poses; simulated seconds per wall second.
//  (b) cost of 1000 installed literals on an observer published at 1 kHz, whose values change
//      every cycle while the literals' truth does not: thread CPU time per cycle, with and
//      without the literals, as a share of one core; and the condition handler's message count,
//      which stays 0 (only truth changes travel), against a run where one literal toggles.
// Every figure is the median of ROUNDS rounds (default 5). On a loaded machine the wall-time
// factor says more about the load than about the simulation: the CPU-time one is printed too.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scc/model/ConditionExpression.h"
#include "scc/runtime/observers/LocalConditionHandler.h"
#include "scc/sim/units/SimSession.h"

using namespace scc;

namespace {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Factor {
  double wall = 0;  // simulated seconds per wall second
  double cpu = 0;   // per second of this thread's CPU time: what one core of its own would do
};

// (a) One round: `seconds` of simulated time.
Factor realTimeFactor(bool moving, double seconds) {
  auto s = sim::SimSession::open(sim::Scene::robotOnly(SCC_ROBOTS_DIR "/armar.urdf"), 1.0);
  if (!s) throw std::runtime_error(s.error().message);
  sim::World& w = (*s)->world();
  const std::map<std::string, float> up = {{"Shoulder 1 L", -1.2f}, {"Elbow L", -1.2f},
                                           {"Upperarm L", 0.5f},    {"Shoulder 1 R", -1.2f},
                                           {"Elbow R", -1.2f},      {"Upperarm R", -0.5f}};
  const std::map<std::string, float> down = {{"Shoulder 1 L", 0.0f}, {"Elbow L", -0.2f},
                                             {"Upperarm L", 0.0f},   {"Shoulder 1 R", 0.0f},
                                             {"Elbow R", -0.2f},     {"Upperarm R", 0.0f}};
  const int steps = int(seconds / w.stepSize());
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = threadCpuSeconds();
  for (int done = 0; done < steps; done += 500) {  // a new target every 0.5 s
    if (moving) w.setJointTargets((done / 500) % 2 == 0 ? up : down);
    w.step(500);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = threadCpuSeconds() - cpuStart;
  const double simulated = double(steps) * w.stepSize();
  return {simulated / wall, simulated / cpu};
}

struct LiteralRound {
  double cpuPerCycleUs = 0;
  std::uint64_t messages = 0;
};

// (b) One round: `cycles` publications of an observer with `fields` datafields, each cycle
// setting every field to a new value; `literals` literals installed (as single-literal
// conditions), never true unless `toggle`, which makes one of them flip every cycle.
LiteralRound literalCost(int literals, int cycles, bool toggle) {
  constexpr int kFields = 100;
  auto observer = std::make_shared<runtime::ObserverBase>("BenchObserver");
  std::vector<std::uint32_t> fields;
  for (int f = 0; f < kFields; ++f)
    fields.push_back(observer->declare("joints", "j" + std::to_string(f), model::Value(0.0f)));
  runtime::LocalConditionHandler handler;
  handler.addObserver(observer);
  std::vector<std::uint64_t> ids;
  for (int k = 0; k < literals; ++k) {
    // Mixed checks, all false for values in [0, 1): larger, inrange, smaller on the fields.
    const std::string field = "BenchObserver.joints.j" + std::to_string(k % kFields);
    const char* checks[] = {" larger(5.0)", " inrange(2.0, 3.0)", " smaller(-1.0)"};
    std::string expression = field + checks[k % 3];
    if (toggle && k == 0) expression = "BenchObserver.joints.j0 larger(0.5)";
    auto term = model::parseConditionTerm(expression);
    if (!term) throw std::runtime_error(term.error().message);
    std::string error;
    ids.push_back(handler.install(
        runtime::ConditionSpec{0, expression, std::move(*term)}, {"Bench"}, [] {}, error));
    if (ids.back() == 0) throw std::runtime_error(error);
  }
  const double start = threadCpuSeconds();
  for (int c = 0; c < cycles; ++c) {
    for (int f = 0; f < kFields; ++f) {
      // Sensor noise in [0, 0.5); field 0 crosses 0.5 every cycle when toggling.
      float v = float((c * 7 + f * 13) % 50) * 0.01f;
      if (toggle && f == 0) v = c % 2 == 0 ? 0.9f : 0.1f;
      observer->set(fields[std::size_t(f)], model::Value(v));
    }
    observer->publish();
  }
  const double cpu = threadCpuSeconds() - start;
  LiteralRound r;
  r.cpuPerCycleUs = cpu / cycles * 1e6;
  r.messages = handler.messages();
  for (auto id : ids)
    handler.remove(id);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::vector<double> standing, moving, standingCpu, movingCpu;
  for (int r = 0; r < rounds; ++r) {  // interleaved, so load changes hit both alike
    const Factor still = realTimeFactor(false, 10.0), moves = realTimeFactor(true, 10.0);
    standing.push_back(still.wall);
    standingCpu.push_back(still.cpu);
    moving.push_back(moves.wall);
    movingCpu.push_back(moves.cpu);
  }
  std::printf("(a) ARMAR-like robot, 1 kHz, one thread, 10 s simulated per round, %d rounds\n",
              rounds);
  std::printf("    real-time factor standing: median %.1f (min %.1f, max %.1f)\n", median(standing),
              *std::min_element(standing.begin(), standing.end()),
              *std::max_element(standing.begin(), standing.end()));
  std::printf("    real-time factor moving:   median %.1f (min %.1f, max %.1f)\n", median(moving),
              *std::min_element(moving.begin(), moving.end()),
              *std::max_element(moving.begin(), moving.end()));

  std::printf("    per CPU second of the stepping thread: standing %.1f, moving %.1f (median)\n",
              median(standingCpu), median(movingCpu));

  constexpr int kCycles = 20000;
  std::vector<double> none, thousand, toggling;
  std::uint64_t quietMessages = 0, toggleMessages = 0;
  for (int r = 0; r < rounds; ++r) {
    none.push_back(literalCost(0, kCycles, false).cpuPerCycleUs);
    const LiteralRound quiet = literalCost(1000, kCycles, false);
    thousand.push_back(quiet.cpuPerCycleUs);
    quietMessages = std::max(quietMessages, quiet.messages);
    const LiteralRound flip = literalCost(1000, kCycles, true);
    toggling.push_back(flip.cpuPerCycleUs);
    toggleMessages = flip.messages;
  }
  const double extra = median(thousand) - median(none);
  std::printf("(b) observer with 100 datafields published at 1 kHz, %d cycles per round\n",
              kCycles);
  std::printf("    per cycle: no literals %.2f us, 1000 literals %.2f us (CPU time, median)\n",
              median(none), median(thousand));
  std::printf("    1000 literals cost %.2f us per 1 ms cycle = %.2f%% of one core (all: %.2f%%)\n",
              extra, extra / 10.0, median(thousand) / 10.0);
  std::printf(
      "    messages to the condition handler: %llu with no truth change (max over rounds)\n",
      static_cast<unsigned long long>(quietMessages));
  std::printf(
      "    with one literal toggling every cycle: %llu messages in %d cycles (%.2f us/cycle)\n",
      static_cast<unsigned long long>(toggleMessages), kCycles, median(toggling));
  return 0;
}
