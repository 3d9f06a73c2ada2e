#include "scc/monitor/MonitorServer.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "scc/monitor/MonitorPage.h"

namespace scc::monitor {
namespace {

constexpr auto kTick = std::chrono::milliseconds(100);

bool isAddress(const std::string& name) {
  unsigned char buf[sizeof(in6_addr)];
  return inet_pton(AF_INET, name.c_str(), buf) == 1 || inet_pton(AF_INET6, name.c_str(), buf) == 1;
}

// The conditions when they changed since this stream sent them last (JSON); empty otherwise.
std::string changedConditions(const ServerOptions& options, std::optional<std::string>& last) {
  if (!options.conditions) return {};
  std::optional<std::string> now = options.conditions();
  if (!now || now == last) return {};
  last = now;
  return *now;
}

// One server-sent event: the snapshot as JSON, records as raw JSON (they are JSON already), and
// the conditions (JSON too) when they changed.
std::string eventText(const MonitorFeed::Snapshot& s, const RunControl* control,
                      const std::string& conditions) {
  std::string data = "{\"seq\":" + std::to_string(s.seq) +
                     ",\"skipped\":" + std::to_string(s.skipped) +
                     ",\"active\":" + nlohmann::json(s.active).dump() + ",\"records\":[";
  for (std::size_t k = 0; k < s.records.size(); ++k) {
    if (k != 0) data += ',';
    data += s.records[k];
  }
  data += "]";
  if (!s.finished.empty()) data += ",\"finished\":" + s.finished;
  if (!s.paused.empty()) data += ",\"paused\":" + s.paused;
  if (control != nullptr)
    data += ",\"breakpoints\":" + nlohmann::json(control->breakStates()).dump();
  if (!conditions.empty()) data += ",\"conditions\":" + conditions;
  data += "}";
  return "data: " + data + "\n\n";
}

}  // namespace

std::unique_ptr<MonitorServer> MonitorServer::start(ServerOptions options, std::string& error) {
  std::unique_ptr<MonitorServer> self(new MonitorServer);
  self->options_ = std::move(options);
  self->server_ = std::make_unique<httplib::Server>();
  httplib::Server& srv = *self->server_;
  MonitorServer* me = self.get();
  // cpp-httplib sets SO_REUSEPORT by default: a second run on the same port would bind too and
  // the kernel would share the pages between the runs. Only SO_REUSEADDR, as any server.
  srv.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // One request per connection: an idle keep-alive connection of the page would hold the end
  // of the run for httplib's keep-alive timeout (5 s).
  srv.set_keep_alive_max_count(1);
  srv.set_payload_max_length(4096);
  // Each open page holds a worker for its event stream: 16, not httplib's 8, so that a few
  // pages (and their reloads) never starve the requests for the page and the chart.
  srv.new_task_queue = [] { return new httplib::ThreadPool(16); };
  // DNS rebinding: a web site whose name resolves to 127.0.0.1 could read the run's values
  // through the page's own browser. Only requests addressed to this server by its address.
  const std::string host = self->options_.host;
  srv.set_pre_routing_handler([host, me](const httplib::Request& req, httplib::Response& res) {
    std::string asked = req.get_header_value("Host");
    std::string name = asked.substr(0, asked.rfind(':'));
    if (!name.empty() && name.front() == '[') name = name.substr(1, name.size() - 2);
    // An address, not a name (a rebinding attack needs a name), or the name it was given.
    bool ok = name == host || name == "localhost" || isAddress(name);
    bool portOk = asked.size() > name.size() &&
                  asked.substr(asked.rfind(':') + 1) == std::to_string(me->port_);
    if (ok && portOk) return httplib::Server::HandlerResponse::Unhandled;
    res.status = 403;
    res.set_content("scc monitor: requests must name this server (Host " + host + ":" +
                        std::to_string(me->port_) + ")\n",
                    "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  });

  srv.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(pageHtml()), "text/html; charset=utf-8");
    res.set_header("Cache-Control", "no-store");
  });
  srv.Get("/chart", [me](const httplib::Request&, httplib::Response& res) {
    res.set_content(me->options_.chart, "application/json");
  });
  srv.Get("/trace", [me](const httplib::Request&, httplib::Response& res) {
    if (!me->options_.trace) {
      res.status = 404;
      return;
    }
    me->connected_ = true;
    res.set_content(*me->options_.trace, "application/x-ndjson");
  });
  srv.Post("/select", [me](const httplib::Request& req, httplib::Response& res) {
    if (me->options_.feed != nullptr) me->options_.feed->select(req.body);
    res.status = 204;
  });
  for (const char* what : {"/resume", "/step", "/break"}) {
    srv.Post(what, [me, what](const httplib::Request& req, httplib::Response& res) {
      RunControl* control = me->options_.control;
      if (control == nullptr) {
        res.status = 404;
        return;
      }
      std::string_view op = what;
      if (op == "/resume") control->resume();
      if (op == "/step") control->step();
      if (op == "/break" && !req.body.empty()) control->toggleBreak(req.body);
      res.status = 204;
    });
  }
  srv.Get("/events", [me](const httplib::Request&, httplib::Response& res) {
    if (me->options_.feed == nullptr) {
      res.status = 404;
      return;
    }
    me->connected_ = true;
    res.set_header("Cache-Control", "no-store");
    auto cursor = std::make_shared<std::uint64_t>(0);
    auto sent = std::make_shared<std::optional<std::string>>();  // the conditions, last sent
    res.set_chunked_content_provider(
        "text/event-stream", [me, cursor, sent](std::size_t, httplib::DataSink& sink) {
          if (me->stopping_) {
            // The last snapshot (the run's end), then the stream ends.
            std::string last = eventText(me->options_.feed->since(*cursor), nullptr,
                                         changedConditions(me->options_, *sent));
            sink.write(last.data(), last.size());
            sink.done();
            return true;
          }
          MonitorFeed::Snapshot s = me->options_.feed->since(*cursor);
          *cursor = s.seq;
          std::string text =
              eventText(s, me->options_.control, changedConditions(me->options_, *sent));
          if (!sink.write(text.data(), text.size())) return false;  // the page went away
          std::this_thread::sleep_for(kTick);
          return true;
        });
  });

  self->port_ =
      self->options_.port == 0
          ? srv.bind_to_any_port(self->options_.host)
          : (srv.bind_to_port(self->options_.host, self->options_.port) ? self->options_.port : -1);
  if (self->port_ <= 0) {
    error = "cannot listen on " + self->options_.host + ":" + std::to_string(self->options_.port) +
            " (in use, or not an address of this machine)";
    return nullptr;
  }
  self->thread_ = std::thread([me] { me->server_->listen_after_bind(); });
  // Server::stop() does nothing before the listening thread runs: wait for it.
  while (!srv.is_running())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return self;
}

std::string MonitorServer::url() const {
  std::string host =
      options_.host.find(':') != std::string::npos ? "[" + options_.host + "]" : options_.host;
  return "http://" + host + ":" + std::to_string(port_) + "/";
}

void MonitorServer::stop() {
  if (stopping_.exchange(true)) return;
  // A stream that is sleeping sends its last snapshot within a tick; then the server ends.
  std::this_thread::sleep_for(2 * kTick);
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

MonitorServer::~MonitorServer() {
  stop();
}

}  // namespace scc::monitor
