#pragma once
// The monitor's web server (cpp-httplib), on its own threads: one page and what it reads.
//   GET  /        the page (page/monitor.html, built into the binary: nothing from the network)
//   GET  /chart   the chart to draw (ChartJson.h)
//   GET  /events  live: server-sent events, a snapshot of the feed every 100 ms (and of the
//                 installed conditions, when they changed)
//   POST /select  live: the state whose values the page shows (the body is its path)
//   POST /resume, /step, /break   live: go on, step, set or take away a breakpoint (body: path)
//   GET  /trace   replay: the trace file (JSON lines), which the page plays back itself
// It listens on the address it is given (scc run makes that 127.0.0.1 unless told otherwise).
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "scc/monitor/MonitorFeed.h"

namespace httplib {
class Server;
}

namespace scc::monitor {

// What the page may do to a live run: its breakpoints (scc/launch/Breakpoints.h).
class RunControl {
 public:
  virtual ~RunControl() = default;
  virtual void resume() = 0;
  virtual void step() = 0;
  virtual void toggleBreak(const std::string& state) = 0;
  [[nodiscard]] virtual std::vector<std::string> breakStates() const = 0;
};

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 0;                      // 0: any free port
  std::string chart;                 // chartJson()
  MonitorFeed* feed = nullptr;       // live
  RunControl* control = nullptr;     // live, with breakpoints
  std::optional<std::string> trace;  // replay: the trace's text
  // Live: the conditions installed now (ConditionsJson.h), nullopt while the run has no
  // condition handler to show; called from the event streams' threads.
  std::function<std::optional<std::string>()> conditions;
};

class MonitorServer {
 public:
  // Listening once it returns; nullptr and `error` set when the address cannot be bound.
  static std::unique_ptr<MonitorServer> start(ServerOptions options, std::string& error);
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] std::string url() const;
  // Whether a page has read the events (or the trace) since the server started.
  [[nodiscard]] bool pageConnected() const { return connected_.load(); }
  // Ends the event streams (a page sees the run end) and the server.
  void stop();

 private:
  MonitorServer() = default;
  ServerOptions options_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  std::atomic<bool> connected_{false};
  std::atomic<bool> stopping_{false};
};

}  // namespace scc::monitor
