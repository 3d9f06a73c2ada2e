#pragma once
// scc run --monitor [HOST:]PORT: the live view of the run (scc/monitor) set up beside it: the
// feed that taps the trace, the chart drawn from the workspace, the conditions of a simulated
// robot's condition handler, and the server, on 127.0.0.1 unless the address says otherwise.
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "scc/launch/Breakpoints.h"
#include "scc/monitor/MonitorFeed.h"
#include "scc/monitor/MonitorServer.h"
#include "scc/resolve/Workspace.h"
#include "scc/runtime/Statechart.h"

namespace scc::runtime {
class LocalConditionHandler;
}

namespace scc::launch {

struct ListenAddress {
  std::string host = "127.0.0.1";
  int port = 0;
};

// "PORT", "HOST:PORT" or "[IPV6]:PORT"; nullopt and `error` set for anything else.
std::optional<ListenAddress> parseListenAddress(const std::string& text, std::string& error);

// Whether `host` is a loopback address (127.0.0.0/8, ::1, localhost): anything else serves the
// run's values to the network, which scc run says.
bool isLoopback(const std::string& host);

class MonitorRun {
 public:
  // The monitor of `state` of `group`, with the page's breakpoints in `breaks` when there are;
  // nullptr and `error` set when it cannot listen.
  static std::unique_ptr<MonitorRun> start(const resolve::Workspace& ws, const model::Group& group,
                                           const model::State& state, const ListenAddress& where,
                                           Breakpoints* breaks, std::string& error);
  monitor::MonitorFeed& feed() { return feed_; }
  runtime::TraceTap& tap() { return feed_; }
  [[nodiscard]] std::string url() const { return server_->url(); }
  // Until a page reads the run's events or `patience` passes: whether a page came. (A signal
  // meanwhile ends scc run through RunSignals.)
  [[nodiscard]] bool waitForPage(std::chrono::milliseconds patience) const;
  // The run is over: pages see how it ended, then the server stops.
  void finish(const runtime::RunResult& result);

  // While the returned object lives, the page shows the conditions `handler` holds (a simulated
  // robot's, SimRun::conditionHandler()). Let it go before the handler does.
  class ShownConditions {
   public:
    ~ShownConditions();
    ShownConditions(const ShownConditions&) = delete;
    ShownConditions& operator=(const ShownConditions&) = delete;

   private:
    friend class MonitorRun;
    explicit ShownConditions(MonitorRun& monitor) : monitor_(monitor) {}
    MonitorRun& monitor_;
  };
  [[nodiscard]] std::unique_ptr<ShownConditions> showConditions(
      const runtime::LocalConditionHandler& handler);

 private:
  class BreakControl;
  [[nodiscard]] std::optional<std::string> conditionsJson() const;
  monitor::MonitorFeed feed_;
  mutable std::mutex conditionsMutex_;  // held while a stream reads the handler
  const runtime::LocalConditionHandler* conditions_ = nullptr;
  std::unique_ptr<monitor::RunControl> control_;
  std::unique_ptr<monitor::MonitorServer> server_;
};

}  // namespace scc::launch
