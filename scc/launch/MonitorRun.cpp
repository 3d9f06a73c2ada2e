#include "scc/launch/MonitorRun.h"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <charconv>
#include <nlohmann/json.hpp>
#include <thread>

#include "scc/monitor/ChartJson.h"
#include "scc/monitor/ConditionsJson.h"
#include "scc/runtime/observers/LocalConditionHandler.h"

namespace scc::launch {

std::optional<ListenAddress> parseListenAddress(const std::string& text, std::string& error) {
  ListenAddress out;
  std::string port = text;
  if (auto colon = text.rfind(':'); colon != std::string::npos) {
    out.host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (out.host.size() >= 2 && out.host.front() == '[' && out.host.back() == ']')
      out.host = out.host.substr(1, out.host.size() - 2);
  }
  auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), out.port);
  if (out.host.empty() || port.empty() || ec != std::errc() || end != port.data() + port.size() ||
      out.port < 0 || out.port > 65535) {
    error = "'" + text + "' is not [HOST:]PORT (for example 8080 or 127.0.0.1:8080; 0: any port)";
    return std::nullopt;
  }
  return out;
}

bool isLoopback(const std::string& host) {
  if (host == "localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

// The page's buttons, on the run's breakpoints.
class MonitorRun::BreakControl : public monitor::RunControl {
 public:
  explicit BreakControl(Breakpoints& breaks) : breaks_(breaks) {}
  void resume() override { breaks_.resume(); }
  void step() override { breaks_.step(); }
  void toggleBreak(const std::string& state) override { breaks_.toggle(state); }
  [[nodiscard]] std::vector<std::string> breakStates() const override { return breaks_.states(); }

 private:
  Breakpoints& breaks_;
};

std::unique_ptr<MonitorRun> MonitorRun::start(const resolve::Workspace& ws,
                                              const model::Group& group, const model::State& state,
                                              const ListenAddress& where, Breakpoints* breaks,
                                              std::string& error) {
  std::unique_ptr<MonitorRun> self(new MonitorRun);
  if (breaks != nullptr) self->control_ = std::make_unique<BreakControl>(*breaks);
  monitor::ServerOptions options;
  options.host = where.host;
  options.port = where.port;
  options.chart = monitor::chartJson(ws, group, state, "live");
  options.feed = &self->feed_;
  options.control = self->control_.get();
  options.conditions = [me = self.get()] { return me->conditionsJson(); };
  self->server_ = monitor::MonitorServer::start(std::move(options), error);
  if (!self->server_) return nullptr;
  return self;
}

bool MonitorRun::waitForPage(std::chrono::milliseconds patience) const {
  auto until = std::chrono::steady_clock::now() + patience;
  while (!server_->pageConnected()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

std::optional<std::string> MonitorRun::conditionsJson() const {
  std::lock_guard lock(conditionsMutex_);
  if (conditions_ == nullptr) return std::nullopt;
  return monitor::conditionsJson(conditions_->view());
}

std::unique_ptr<MonitorRun::ShownConditions> MonitorRun::showConditions(
    const runtime::LocalConditionHandler& handler) {
  std::lock_guard lock(conditionsMutex_);
  conditions_ = &handler;
  return std::unique_ptr<ShownConditions>(new ShownConditions(*this));
}

MonitorRun::ShownConditions::~ShownConditions() {
  std::lock_guard lock(monitor_.conditionsMutex_);
  monitor_.conditions_ = nullptr;
}

void MonitorRun::finish(const runtime::RunResult& result) {
  nlohmann::json summary{{"endState", result.endState},
                         {"event", result.event},
                         {"reason", result.reason},
                         {"durationMs", result.durationMs}};
  feed_.finish(summary.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  server_->stop();
}

}  // namespace scc::launch
