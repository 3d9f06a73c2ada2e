// bench/remote: distributed statecharts over Ice on 127.0.0.1, with a real
// scc-offerer process started the way scc run starts it.
//   (a) EchoTop: one remote state (Echo) entered, reaching its end, and the parent's transition
//       to its end state, against a raw Ice twoway round trip of the same request and reply
//       sizes to the same process, interleaved in the same run;
//   (b) kill -9 of the offerer while its state Hold is active, to the parent's Failure;
//   (c) EchoTop with every group in this process (scc run --single-process).
// Prints medians; run by hand (see bench/README.md).
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "scc/launch/ProgramBuilder.h"
#include "scc/resolve/Workspace.h"
#include "scc/runtime/PluginLoader.h"
#include "scc/runtime/Statechart.h"
#include "scc/wire/IceRemoteStates.h"
#include "scc/wire/IceSetup.h"
#include "scc/wire/IceValues.h"
#include "scc/wire/LocalLocator.h"
#include "scc/wire/OffererLauncher.h"

namespace {

using namespace scc;
using Clock = std::chrono::steady_clock;
using runtime::Value;

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0
                   : v[std::min(v.size() - 1,
                                static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

struct Charts {
  Charts() {
    ws.addSearchRoot(std::filesystem::path(SCC_ICE_TEST_DATA) / "IceTests");
    ws.load();
    std::string error;
    if (!runtime::loadPlugin(SCC_ICE_TEST_PLUGIN, registry, error)) throw std::runtime_error(error);
  }
  std::shared_ptr<const runtime::Program> program(const std::string& group,
                                                  const std::string& state) {
    launch::BuildOptions options;
    options.registry = &registry;
    auto p = launch::buildProgram(ws, *ws.findGroup(group), state, options);
    if (!p || diags.hasErrors()) throw std::runtime_error("bench chart does not load");
    return *p;
  }
  SourceManager sources;
  DiagnosticEngine diags{sources};
  resolve::Workspace ws{sources, diags};
  runtime::StateRegistry registry;
};

// One EchoTop run, start to end; `remote` null for the single-process run.
double runEcho(const std::shared_ptr<const runtime::Program>& program,
               runtime::RemoteStates* remote) {
  auto chart = std::make_unique<runtime::Statechart>(program);
  chart->setRemoteStates(remote);
  auto t0 = Clock::now();
  chart->start({{"n", Value(std::int32_t{21})}});
  runtime::RunResult r = chart->wait(std::chrono::seconds(10));
  double t = ms(Clock::now() - t0);
  if (!r.ok() || r.endState != "Success")
    throw std::runtime_error("EchoTop did not succeed: " + r.reason);
  return t;
}

// The bytes of the wire arguments of enter (request) and finished (the reply that ends it).
std::pair<int, int> visitSizes(const std::shared_ptr<Ice::Communicator>& c) {
  wire::Params in = wire::encodeParams({{"n", Value(std::int32_t{21})}});
  wire::Params out = wire::encodeParams({{"doubled", Value(std::int32_t{42})}});
  auto callback = Ice::uncheckedCast<wire::VisitCallbackPrx>(
      c->stringToProxy("00000000-0000-0000-0000-000000000000"));
  Ice::OutputStream request(c), reply(c);
  request.write(Ice::Long{1});
  request.write(std::string("Echo"));
  request.write(in);
  request.write(callback);
  reply.write(Ice::Long{1});
  reply.write(std::string("Done"));
  reply.write(out);
  reply.write(std::string());
  return {static_cast<int>(request.b.size()), static_cast<int>(reply.b.size())};
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = argc > 1 ? std::stoi(argv[1]) : 2000;
  int kills = argc > 2 ? std::stoi(argv[2]) : 30;
  signal(SIGPIPE, SIG_IGN);
  Charts charts;
  auto echoTop = charts.program("IceMainGroup", "EchoTop");
  auto holdTop = charts.program("IceMainGroup", "HoldOrRecover");

  auto communicator = wire::makeCommunicator();
  auto locator = std::make_unique<wire::LocalLocator>(communicator);
  communicator->setDefaultLocator(
      Ice::uncheckedCast<Ice::LocatorPrx>(communicator->stringToProxy(locator->proxy())));
  auto launcher = std::make_unique<wire::OffererLauncher>(
      communicator, *locator,
      std::vector<std::string>{SCC_OFFERER, "--no-default-package-path", "--package-path",
                               (std::filesystem::path(SCC_ICE_TEST_DATA) / "IceTests").string(),
                               "--plugin", SCC_ICE_TEST_PLUGIN,
                               "--Ice.Default.Locator=" + locator->proxy()});
  std::string error;
  if (!launcher->start("IceRemoteGroup", std::chrono::seconds(20), error)) {
    std::cerr << "bench: " << error << '\n';
    return 1;
  }
  auto remote = std::make_unique<wire::IceRemoteStates>(communicator,
                                                        std::set<std::string>{"IceRemoteGroup"});
  auto offerer = Ice::uncheckedCast<wire::RemoteStateOffererPrx>(
      communicator->stringToProxy(wire::offererProxy("IceRemoteGroup")));
  auto [requestBytes, replyBytes] = visitSizes(communicator);
  Ice::ByteSeq payload(static_cast<std::size_t>(requestBytes));

  // (a) and (c), interleaved round by round so that both see the same machine load.
  std::vector<double> remoteRuns, pings, localRuns;
  for (int i = 0; i < 200; ++i) {  // warm-up: connections, caches, the offerer's compiled state
    runEcho(echoTop, remote.get());
    offerer->echo(payload, replyBytes);
    runEcho(echoTop, nullptr);
  }
  for (int i = 0; i < rounds; ++i) {
    remoteRuns.push_back(runEcho(echoTop, remote.get()));
    auto t0 = Clock::now();
    offerer->echo(payload, replyBytes);
    pings.push_back(ms(Clock::now() - t0));
    localRuns.push_back(runEcho(echoTop, nullptr));
  }

  // (b) kill -9 while Hold is active, to the parent's Failure (the end of the run: Recovered).
  std::vector<double> failures;
  std::string marker =
      (std::filesystem::temp_directory_path() / ("scc-bench-" + std::to_string(getpid()))).string();
  for (int k = 0; k < kills; ++k) {
    std::filesystem::remove(marker + ".entered");
    auto chart = std::make_unique<runtime::Statechart>(holdTop);
    chart->setRemoteStates(remote.get());
    chart->start({{"marker", Value(marker)}});
    auto until = Clock::now() + std::chrono::seconds(20);
    while (!std::filesystem::exists(marker + ".entered") && Clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    // Hold runs: let the offerer's answer to the entry arrive first (an entry that was not
    // answered when its connection was lost is sent again to the restarted offerer).
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    pid_t pid = launcher->pidOf("IceRemoteGroup");
    auto t0 = Clock::now();
    kill(pid, SIGKILL);
    runtime::RunResult r = chart->wait(std::chrono::seconds(10));
    failures.push_back(ms(Clock::now() - t0));
    if (!r.ok() || r.endState != "Recovered")
      throw std::runtime_error("no Failure after kill -9: " + r.reason);
  }
  std::filesystem::remove(marker + ".entered");

  double a = median(remoteRuns), p = median(pings), c = median(localRuns);
  std::printf(
      "(a) remote state round trip (EchoTop over Ice): median %.1f us, p90 %.1f us (%d runs)\n",
      a * 1000, percentile(remoteRuns, 0.9) * 1000, rounds);
  std::printf(
      "    raw Ice twoway of the same size (%d B request, %d B reply): median %.1f us, p90 %.1f "
      "us\n",
      requestBytes, replyBytes, p * 1000, percentile(pings, 0.9) * 1000);
  std::printf("    ratio remote state / raw twoway: %.2fx (goal <= 2.5x)\n", a / p);
  std::printf(
      "(b) kill -9 -> Failure in the parent: median %.2f ms, max %.2f ms (%d kills; goal < 50 "
      "ms)\n",
      median(failures), *std::max_element(failures.begin(), failures.end()), kills);
  std::printf(
      "(c) EchoTop in one process (--single-process): median %.1f us; remote / local %.1fx\n",
      c * 1000, a / c);
  std::printf("    offerer restarts: %d\n", launcher->restarts());
  remote.reset();
  launcher->stopAll();
  launcher.reset();
  locator.reset();
  communicator->destroy();
  return 0;
}
