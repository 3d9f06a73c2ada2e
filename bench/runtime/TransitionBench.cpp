// ns and allocations per transition of the scc runtime, and the same transitions in
// Boost.Statechart, in one binary (goal: not slower than Boost.Statechart). See bench/README.md.
//  Deep:  Ping <-> Pong, leaves three levels below the top state, 4 int parameters mapped
//         from their parent on each transition (exit + mapping + enter).
//  Loop:  Self -> Self with one int mapped.
#include <benchmark/benchmark.h>

#include <boost/mpl/list.hpp>
#include <boost/statechart/custom_reaction.hpp>
#include <boost/statechart/event.hpp>
#include <boost/statechart/simple_state.hpp>
#include <boost/statechart/state.hpp>
#include <boost/statechart/state_machine.hpp>
#include <boost/statechart/transition.hpp>

#include "AllocationCounter.h"
#include "scc/launch/ProgramBuilder.h"
#include "scc/resolve/Workspace.h"
#include "scc/runtime/Statechart.h"

namespace {

namespace sc = boost::statechart;
using scc::runtime::Event;
using scc::runtime::Instance;
using scc::runtime::Statechart;

// ---- scc -------------------------------------------------------------------------------------

struct SccChart {
  explicit SccChart(const char* state) {
    ws.addSearchRoot(SCC_BENCH_DATA);
    ws.load();
    scc::launch::BuildOptions options;
    auto program = scc::launch::buildProgram(ws, *ws.findGroup("BenchGroup"), state, options);
    if (!program || diags.hasErrors()) throw std::runtime_error("bench chart does not load");
    chart = std::make_unique<Statechart>(*program);
    chart->start({});
    go = *chart->program().findEvent("Go");
  }
  scc::SourceManager sources;
  scc::DiagnosticEngine diags{sources};
  scc::resolve::Workspace ws{sources, diags};
  std::unique_ptr<Statechart> chart;
  scc::runtime::EventId go = 0;
};

void postGo(SccChart& c, Instance& level) {
  Instance& leaf = *level.activeChildInstance();
  Event e;
  e.id = c.go;
  e.source = &leaf;
  e.generation = leaf.generation.load(std::memory_order_relaxed);
  c.chart->post(std::move(e));
}

void report(benchmark::State& state, std::uint64_t allocations) {
  state.counters["allocs/transition"] = benchmark::Counter(static_cast<double>(allocations) /
                                                           static_cast<double>(state.iterations()));
}

void BM_Scc_Deep4Params(benchmark::State& state) {
  SccChart c("Deep");
  Instance& mid2 =
      *c.chart->root().activeChildInstance()->activeChildInstance();  // Deep/Outer/Inner
  for (int i = 0; i < 1000; ++i)
    postGo(c, mid2);  // warm up: instances and queues exist
  std::uint64_t before = scc::bench::allocationCount();
  for (auto _ : state)
    postGo(c, mid2);
  report(state, scc::bench::allocationCount() - before);
  if (c.chart->eventsDropped() != 0) state.SkipWithError("events were dropped");
}
BENCHMARK(BM_Scc_Deep4Params);

void BM_Scc_SelfLoop1Int(benchmark::State& state) {
  SccChart c("Loop");
  Instance& top = c.chart->root();
  for (int i = 0; i < 1000; ++i)
    postGo(c, top);
  std::uint64_t before = scc::bench::allocationCount();
  for (auto _ : state)
    postGo(c, top);
  report(state, scc::bench::allocationCount() - before);
  if (c.chart->eventsDropped() != 0) state.SkipWithError("events were dropped");
}
BENCHMARK(BM_Scc_SelfLoop1Int);

// ---- Boost.Statechart: the same two charts ---------------------------------------------------

struct EvGo : sc::event<EvGo> {};

struct DeepTop;
struct DeepMachine : sc::state_machine<DeepMachine, DeepTop> {};
struct Outer;
struct DeepTop : sc::simple_state<DeepTop, DeepMachine, Outer> {};
struct Inner;
struct Outer : sc::simple_state<Outer, DeepTop, Inner> {};
struct Ping;
struct Inner : sc::simple_state<Inner, Outer, Ping> {
  int a = 1, b = 2, c = 3, d = 4;  // the parent's inputs
};
// A leaf copies the four parameters from its parent when it is entered, as scc maps them.
template <typename Self, typename Next>
struct Leaf : sc::state<Self, Inner> {
  using reactions = sc::transition<EvGo, Next>;
  explicit Leaf(typename sc::state<Self, Inner>::my_context ctx) : sc::state<Self, Inner>(ctx) {
    const Inner& p = this->template context<Inner>();
    a = p.a;
    b = p.b;
    c = p.c;
    d = p.d;
    benchmark::DoNotOptimize(a + b + c + d);
  }
  int a, b, c, d;
};
struct Pong;
struct Ping : Leaf<Ping, Pong> {
  using Leaf::Leaf;
};
struct Pong : Leaf<Pong, Ping> {
  using Leaf::Leaf;
};

void BM_Boost_Deep4Params(benchmark::State& state) {
  DeepMachine m;
  m.initiate();
  EvGo go;
  for (int i = 0; i < 1000; ++i)
    m.process_event(go);
  std::uint64_t before = scc::bench::allocationCount();
  for (auto _ : state)
    m.process_event(go);
  report(state, scc::bench::allocationCount() - before);
}
BENCHMARK(BM_Boost_Deep4Params);

struct LoopSelf;
struct LoopTop;
struct LoopMachine : sc::state_machine<LoopMachine, LoopTop> {};
struct LoopTop : sc::simple_state<LoopTop, LoopMachine, LoopSelf> {
  int n = 1;
};
struct LoopSelf : sc::state<LoopSelf, LoopTop> {
  using reactions = sc::transition<EvGo, LoopSelf>;
  explicit LoopSelf(my_context ctx) : my_base(ctx), n(context<LoopTop>().n) {
    benchmark::DoNotOptimize(n);
  }
  int n;
};

void BM_Boost_SelfLoop1Int(benchmark::State& state) {
  LoopMachine m;
  m.initiate();
  EvGo go;
  for (int i = 0; i < 1000; ++i)
    m.process_event(go);
  std::uint64_t before = scc::bench::allocationCount();
  for (auto _ : state)
    m.process_event(go);
  report(state, scc::bench::allocationCount() - before);
}
BENCHMARK(BM_Boost_SelfLoop1Int);

}  // namespace

BENCHMARK_MAIN();
