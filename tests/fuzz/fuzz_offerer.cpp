// libFuzzer target over an offerer's bookkeeping of visits: the requests of RemoteStateOfferer
// (enter, sendEvent, breakVisit, echo, ping, groupName, publicStates) as the dispatch hands them
// to wire::OffererServant, from up to three callers (Ice connections), in any order, and the
// callers going away (their connection closes). The servant runs its visits with a real
// runtime::VisitRunner over a tiny group compiled at startup (the states below); the replies
// (VisitCallback::finished) come back over the caller's connection to a callback object of the
// caller, as in a distributed run. Everything is in this process, on 127.0.0.1.
//
// The input is a sequence of operations, read with FuzzedDataProvider: each names its caller,
// a visit id (mostly 0..7, sometimes any 64-bit value), a state or event name (known, unknown,
// or fuzzed bytes), parameters (known and unknown names and types, JSON that fits, that does
// not, or values too large for a message) and the callback (the caller's object, or one that does
// not exist). A fresh servant serves each input.
//
// Checked beyond "no crash, no sanitizer report", against a model of what the servant promises
// (scc/wire/OffererServant.h, scc/wire/RemoteStateOfferer.ice):
//   - an enter starts at most one visit; a visit broken before its enter never starts and is
//     never reported; every other enter ends in exactly one finished() with its visit id
//     (at once for an unknown state, bad inputs or a state that ends on entry);
//   - sendEvent is false for a visit that is not running, and ends at most that visit;
//   - breakVisit of a running visit breaks it (no finished() follows), and touches nothing else;
//   - when a caller's connection closes, every visit it still runs is broken;
//   - at the end nothing runs that no caller can reach, and every reply expected has arrived
//     and decodes (outputs over Ice.MessageSizeMax must come as a Failure with a reason: a
//     larger reply would close the caller's connection, and the replies would be missing);
//   - an enter without a callback, or with the id of a visit the caller still runs, is refused
//     (the call fails) and changes nothing;
//   - echo answers with as many bytes as asked (none for a negative count), and refuses a
//     reply over Ice.MessageSizeMax before making it.
//
// Found by it, and fixed in OffererServant (reproducers in crashes/offerer/): an enter whose
// callback proxy is null crashed the offerer; a caller whose first request was a breakVisit
// never had its visits broken when its connection closed; a visit id entered again while its
// visit ran lost the first visit (no break reached it, it outlived its caller); echo allocated
// whatever replyBytes asked (up to 2 GiB) before Ice refused the reply.
// SCC_FUZZ_PRINT=1 prints each operation and what became of it.
#include <fuzzer/FuzzedDataProvider.h>

#include <Ice/Ice.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <vector>

#include "FuzzChecks.h"
#include "scc/launch/WorkspaceLibrary.h"
#include "scc/resolve/Workspace.h"
#include "scc/runtime/VisitRunner.h"
#include "scc/wire/IceValues.h"
#include "scc/wire/OffererServant.h"

namespace {

namespace fs = std::filesystem;
using scc::fuzz::violated;
using scc::wire::Param;
using scc::wire::Params;
using Clock = std::chrono::steady_clock;

bool envSet(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' && std::string_view(v) != "0";
}
// SCC_FUZZ_PRINT=1: each operation and what became of it, on stderr (to read a reproducer).
const bool kPrint = envSet("SCC_FUZZ_PRINT");

std::string shortText(std::string_view s) {
  std::string out =
      s.size() > 40 ? std::string(s.substr(0, 40)) + "...(" + std::to_string(s.size()) + " bytes)"
                    : std::string(s);
  return "'" + out + "'";
}

// ---------------------------------------------------------------------------------------------
// The group the offerer serves, in memory (the paths do not exist on disk). Leaf has no code:
// it waits until an event is sent to the visit, so every visit ends on the caller's request
// and the fuzzer's runs do not depend on time.
const fs::path kGroupDir = "/scc-fuzz/P/source/P/statecharts/O";

constexpr std::string_view kGroupFile = R"x(<?xml version="1.0" encoding="utf-8"?>
<StatechartGroup name="O" package="P" generateContext="true">
	<Proxies/>
	<State filename="Wait.xml" visibility="public"/>
	<State filename="Quick.xml" visibility="public"/>
	<State filename="Needs.xml" visibility="public"/>
	<State filename="Nested.xml" visibility="public"/>
	<State filename="Leaf.xml"/>
</StatechartGroup>
)x";

constexpr std::string_view kLeaf = R"x(<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Leaf" uuid="5CC0F022-0000-4000-8000-0000000001A1" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Go"/>
		<Event name="Again"/>
		<Event name="Abort"/>
	</Events>
	<Transitions/>
</State>
)x";

// Waits in Leaf: Go ends it (its inputs as its outputs), Again enters Leaf again, Abort ends it
// in Aborted.
constexpr std::string_view kWait = R"x(<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Wait" uuid="5CC0F022-0000-4000-8000-0000000001A2" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="yes">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":1}}' docValue="1"/>
		</Parameter>
		<Parameter name="label" type="::armarx::StringVariantData" docType="string" optional="yes"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="yes"/>
		<Parameter name="label" type="::armarx::StringVariantData" docType="string" optional="yes"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<LocalState name="Idle" refuuid="5CC0F022-0000-4000-8000-0000000001A1" left="10" top="10" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="300" top="10" boundingSquareSize="100"/>
		<EndState name="Aborted" event="Aborted" left="300" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success"/>
		<Event name="Aborted"/>
	</Events>
	<StartState substateName="Idle">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Idle" to="Success" eventName="Go">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Parent" from="n" to="n"/>
				<ParameterMapping sourceType="Parent" from="label" to="label"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Idle" to="Idle" eventName="Again">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Idle" to="Aborted" eventName="Abort">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>
)x";

// Ends as it is entered.
constexpr std::string_view kQuick = R"x(<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Quick" uuid="5CC0F022-0000-4000-8000-0000000001A3" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Done" left="300" top="10" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Done"/>
	</Events>
	<StartState substateName="Done">
		<ParameterMappings/>
	</StartState>
	<Transitions/>
</State>
)x";

// A required input without a default: entered without it (or with another type), it fails.
constexpr std::string_view kNeeds = R"x(<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Needs" uuid="5CC0F022-0000-4000-8000-0000000001A4" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="target" type="::armarx::Vector3Base" docType="Vector3" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Idle" refuuid="5CC0F022-0000-4000-8000-0000000001A1" left="10" top="10" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="300" top="10" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success"/>
	</Events>
	<StartState substateName="Idle">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Idle" to="Success" eventName="Go">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>
)x";

// Wait one level down: the caller's events reach Inner, which has no transition for them.
constexpr std::string_view kNested = R"x(<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Nested" uuid="5CC0F022-0000-4000-8000-0000000001A5" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Inner" refuuid="5CC0F022-0000-4000-8000-0000000001A2" left="10" top="10" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="300" top="10" boundingSquareSize="100"/>
		<EndState name="Aborted" event="Aborted" left="300" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success"/>
		<Event name="Aborted"/>
	</Events>
	<StartState substateName="Inner">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Inner" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Inner" to="Aborted" eventName="Aborted">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>
)x";

const std::vector<std::string> kPublicStates = {"Wait", "Quick", "Needs", "Nested"};

// The names, types and values the operations pick from (else fuzzed bytes).
const std::vector<std::string> kStateNames = {"Wait",   "Quick", "Needs", "Nested", "Leaf",
                                              "NoSuch", "",      "wait",  "O::Wait"};
const std::vector<std::string> kEventNames = {"Go",   "Again",   "Abort",  "Success", "Aborted",
                                              "Done", "Failure", "NoSuch", ""};
const std::vector<std::string> kParamNames = {"n", "label", "target", "x", ""};
const std::vector<std::string> kTypeNames = {
    "int",       "string",      "Vector3", "float",         "bool",
    "List(int)", "Map(string)", "Nope",    "List(Vector3)", "::armarx::IntVariantData",
    "",          "Pose"};
const std::vector<std::string> kJsonValues = {
    "3",   "-1",   "\"a\"", R"({"x":1,"y":2,"z":3})", "[1,2]",        "true",
    "1.5", "null", "{",     "9223372036854775808",    R"({"a":"b"})", "\"\\ud800\"",
    "[]",  ""};

// ---------------------------------------------------------------------------------------------
// The state library, compiled once.

struct Library {
  scc::SourceManager sources;
  scc::DiagnosticEngine diags{sources};
  scc::resolve::Workspace ws{sources, diags};
  std::unique_ptr<scc::launch::WorkspaceLibrary> library;

  Library() {
    ws.setLoadThreads(1);
    ws.addMemoryFile(kGroupDir / "O.scgxml", std::string(kGroupFile));
    ws.addMemoryFile(kGroupDir / "Leaf.xml", std::string(kLeaf));
    ws.addMemoryFile(kGroupDir / "Wait.xml", std::string(kWait));
    ws.addMemoryFile(kGroupDir / "Quick.xml", std::string(kQuick));
    ws.addMemoryFile(kGroupDir / "Needs.xml", std::string(kNeeds));
    ws.addMemoryFile(kGroupDir / "Nested.xml", std::string(kNested));
    ws.load();
    library = std::make_unique<scc::launch::WorkspaceLibrary>(ws, scc::launch::BuildOptions{});
    // Compiled here, so that the inputs do not pay for it, and so that a state that does not
    // compile is found at once (the target would test nothing).
    for (const std::string& s : kPublicStates) {
      auto p = library->program("O", s);
      if (!p) violated("a state of the fuzzed offerer does not compile", p.error().message);
    }
  }
};

// ---------------------------------------------------------------------------------------------
// The wire: an offerer's communicator with an adapter on 127.0.0.1, a caller's communicator
// whose connections carry its callback object (bidirectional, as IceRemoteStates does).

// Ice.MessageSizeMax of both ends, in bytes: 64 KiB instead of Ice's 1 MiB, so that values that
// do not fit in a message cost a sixteenth of the time to make and decode.
constexpr std::size_t kMessageSizeMax = 64 * 1024;

Ice::InitializationData iceInit() {
  Ice::InitializationData init;
  init.properties = Ice::createProperties();
  init.properties->setProperty("Ice.MessageSizeMax", std::to_string(kMessageSizeMax / 1024));
  init.properties->setProperty("Ice.Warn.Connections", "0");
  init.properties->setProperty("Ice.Warn.Dispatch", "0");
  // Connections stay until the fuzzer closes them.
  init.properties->setProperty("Ice.ACM.Close", "0");
  init.properties->setProperty("Ice.ACM.Heartbeat", "0");
  init.properties->setProperty("Ice.ThreadPool.Server.Size", "1");
  init.properties->setProperty("Ice.ThreadPool.Client.Size", "1");
  return init;
}

// Hands out the offerer's end of each connection a caller makes (Current::con).
class Grabber : public Ice::Blobject {
 public:
  bool ice_invoke(std::vector<Ice::Byte> /*in*/, std::vector<Ice::Byte>& /*out*/,
                  const Ice::Current& current) override {
    std::lock_guard lock(mutex_);
    con_ = current.con;
    return true;
  }
  std::shared_ptr<Ice::Connection> take() {
    std::lock_guard lock(mutex_);
    return std::move(con_);
  }

 private:
  std::mutex mutex_;
  std::shared_ptr<Ice::Connection> con_;
};

struct Reply {
  // The caller's end, held: the connection cannot go and another take its address meanwhile.
  std::shared_ptr<Ice::Connection> con;
  long long visit;
  std::string event;
  std::string reason;
  std::string error;  // of decoding the outputs
};

// The callers' callback object: records every finished().
class Recorder : public scc::wire::VisitCallback {
 public:
  void finished(long long visit, std::string event, Params outputs, std::string reason,
                const Ice::Current& current) override {
    std::string error;
    (void)scc::wire::decodeParams(outputs, error);
    {
      std::lock_guard lock(mutex_);
      replies_.push_back({current.con, visit, std::move(event), std::move(reason), error});
    }
    changed_.notify_all();
  }
  void progress(long long /*visit*/, Ice::StringSeq /*active*/,
                const Ice::Current& /*current*/) override {}
  std::vector<Reply> take() {
    std::lock_guard lock(mutex_);
    std::vector<Reply> out(replies_.begin(), replies_.end());
    replies_.clear();
    return out;
  }
  // Waits until `count` replies are there (or the deadline passes); returns how many are.
  std::size_t waitFor(std::size_t count, Clock::time_point deadline) {
    std::unique_lock lock(mutex_);
    changed_.wait_until(lock, deadline, [&] { return replies_.size() >= count; });
    return replies_.size();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Reply> replies_;
};

struct Wire {
  std::shared_ptr<Ice::Communicator> offerer = Ice::initialize(iceInit());
  std::shared_ptr<Ice::Communicator> caller = Ice::initialize(iceInit());
  std::shared_ptr<Ice::ObjectAdapter> adapter;
  std::shared_ptr<Ice::ObjectAdapter> callbacks;
  std::shared_ptr<Grabber> grabber = std::make_shared<Grabber>();
  std::shared_ptr<Recorder> recorder = std::make_shared<Recorder>();
  std::string grabProxy;
  std::size_t connections = 0;  // made so far

  ~Wire() {
    caller->destroy();
    offerer->destroy();
  }
  Wire(const Wire&) = delete;
  Wire& operator=(const Wire&) = delete;

  Wire() {
    adapter = offerer->createObjectAdapterWithEndpoints("Offerer", "tcp -h 127.0.0.1 -p 0");
    auto grab = adapter->add(grabber, Ice::stringToIdentity("grab"));
    adapter->activate();
    grabProxy = offerer->proxyToString(grab);
    callbacks = caller->createObjectAdapter("");
    callbacks->add(recorder, Ice::stringToIdentity("callback"));
    callbacks->activate();
  }

  // A new connection of caller `who` (Ice connection id "c<who>": one per caller), both ends.
  std::pair<std::shared_ptr<Ice::Connection>, std::shared_ptr<Ice::Connection>> connect(
      std::size_t who) {
    auto prx = caller->stringToProxy(grabProxy)->ice_connectionId("c" + std::to_string(who));
    auto con = prx->ice_getConnection();
    con->setAdapter(callbacks);
    const std::vector<Ice::Byte> in;
    std::vector<Ice::Byte> out;
    prx->ice_invoke("grab", Ice::OperationMode::Normal, in, out);
    auto offererEnd = grabber->take();
    if (!offererEnd) violated("the offerer's end of a connection was not seen");
    ++connections;
    return {con, offererEnd};
  }
};

// ---------------------------------------------------------------------------------------------
// The process: the library, the wire, the runner and the callers' connections live as long as it
// does; each input gets a fresh servant.

constexpr std::size_t kCallers = 3;

struct Link {
  std::shared_ptr<Ice::Connection> con;      // the caller's end
  std::shared_ptr<Ice::Connection> offerer;  // the offerer's end (Current::con)
};

// Ice 3.7.8 keeps some 6 KB for every connection a communicator made, closed or not, until the
// communicator is destroyed: the wire is made anew after this many.
constexpr std::size_t kConnectionsPerWire = 4096;

struct Process {
  Library library;
  std::unique_ptr<Wire> wire = std::make_unique<Wire>();
  scc::runtime::VisitRunner runner{*library.library};
  std::array<Link, kCallers> links;
  // Servants of earlier inputs that saw connections close: kept until no close callback can
  // still call them (it runs on an Ice thread, some time after the close).
  struct Retired {
    Clock::time_point until;
    std::shared_ptr<scc::wire::OffererServant> servant;
  };
  std::deque<Retired> retired;

  ~Process() {
    // Ice's threads first (they may still be closing a connection for a retired servant).
    links = {};
    wire.reset();
    runner.breakAll();
    retired.clear();
  }

  // Between inputs. The connections that stay open no longer have a servant's close callback.
  void renewWire() {
    if (wire->connections < kConnectionsPerWire) return;
    links = {};
    wire.reset();  // waits for Ice's threads (a close callback of a retired servant among them)
    wire = std::make_unique<Wire>();
  }
};

Process& process() {
  static Process instance;
  return instance;
}

// ---------------------------------------------------------------------------------------------
// One input.

constexpr std::size_t kMaxOps = 48;
constexpr auto kPatience = std::chrono::seconds(5);

// What the servant must do for one caller in this input, as far as it can be known.
struct Caller {
  std::map<long long, bool> running;  // visit id -> its enter had the caller's own callback
  std::set<long long> brokenEarly;    // broken before they were entered
  std::map<long long, int> replies;   // visit id -> finished() expected
  std::size_t expected = 0;           // replies expected on this connection
};

class Input {
 public:
  explicit Input(FuzzedDataProvider& in) : in_(in), p_(process()) {
    p_.renewWire();
    servant_ = std::make_shared<scc::wire::OffererServant>("O", kPublicStates, p_.runner);
    base_.adapter = p_.wire->adapter;
    base_.id = Ice::stringToIdentity("ORemoteStateOfferer");
    callback_ = Ice::uncheckedCast<scc::wire::VisitCallbackPrx>(
        p_.wire->offerer->stringToProxy("callback"));
    noCallback_ =
        Ice::uncheckedCast<scc::wire::VisitCallbackPrx>(p_.wire->offerer->stringToProxy("nobody"));
  }

  void run() {
    if (p_.runner.activeVisits() != 0) violated("visits of an earlier input still run");
    (void)p_.wire->recorder->take();
    for (std::size_t op = 0; op < kMaxOps && in_.remaining_bytes() > 0; ++op)
      step();
    finish();
  }

 private:
  Link& link(std::size_t who) {
    Link& l = p_.links[who];
    if (!l.con) std::tie(l.con, l.offerer) = p_.wire->connect(who);
    return l;
  }

  Ice::Current current(std::size_t who, const char* operation) {
    Ice::Current cur = base_;
    cur.con = link(who).offerer;
    cur.operation = operation;
    return cur;
  }

  long long visitId() {
    if (in_.ConsumeIntegralInRange<int>(0, 15) != 0) return in_.ConsumeIntegralInRange<int>(0, 7);
    return in_.ConsumeIntegral<long long>();
  }

  std::string pick(const std::vector<std::string>& names) {
    auto i = in_.ConsumeIntegralInRange<std::size_t>(0, names.size());
    if (i < names.size()) return names[i];
    return in_.ConsumeRandomLengthString(64);
  }

  std::string jsonValue() {
    switch (in_.ConsumeIntegralInRange<int>(0, 7)) {
      case 0:
        return in_.ConsumeRandomLengthString(256);
      case 1: {
        // A long string, up to 16 KiB; one in 16 around Ice.MessageSizeMax (64 KiB here), where
        // Wait's outputs (it hands its label on) no longer fit in a reply.
        std::size_t n =
            in_.ConsumeIntegralInRange<int>(0, 15) == 0
                ? kMessageSizeMax - 2048 + in_.ConsumeIntegralInRange<std::size_t>(0, 4096)
                : std::size_t{1} << in_.ConsumeIntegralInRange<int>(4, 14);
        return "\"" + std::string(n, 'a') + "\"";
      }
      default:
        return pick(kJsonValues);
    }
  }

  Params params() {
    Params out;
    int n = in_.ConsumeIntegralInRange<int>(0, 3);
    for (int i = 0; i < n; ++i) {
      Param p;
      p.name = pick(kParamNames);
      p.type = pick(kTypeNames);
      p.json = jsonValue();
      out.push_back(std::move(p));
    }
    return out;
  }

  // The runner's count of visits after an operation: `before` and `change`.
  void expectRunning(std::size_t before, long change, const char* what) {
    std::size_t now = p_.runner.activeVisits();
    if (static_cast<long>(now) - static_cast<long>(before) != change) {
      violated(what, "visits running before: " + std::to_string(before) + ", after: " +
                         std::to_string(now) + ", expected a change of " + std::to_string(change));
    }
  }

  void step() {
    std::size_t who = in_.ConsumeIntegralInRange<std::size_t>(0, kCallers - 1);
    switch (in_.ConsumeIntegralInRange<int>(0, 9)) {
      case 0:
      case 1:
      case 2:
        enter(who);
        break;
      case 3:
      case 4:
        sendEvent(who);
        break;
      case 5:
      case 6:
        breakVisit(who);
        break;
      case 7:
        close(who);
        break;
      case 8:
        echo(who);
        break;
      default:
        other(who);
        break;
    }
  }

  void enter(std::size_t who) {
    Caller& c = callers_[who];
    long long visit = visitId();
    std::string state = pick(kStateNames);
    Params inputs = params();
    bool own = in_.ConsumeIntegralInRange<int>(0, 7) != 0;
    bool null = !own && in_.ConsumeBool();
    auto callback = null ? nullptr : own ? callback_ : noCallback_;

    bool early = c.brokenEarly.contains(visit);
    bool duplicate = !null && !early && c.running.contains(visit);
    Ice::Current cur = current(who, "enter");
    std::size_t before = p_.runner.activeVisits();
    std::string refused;
    try {
      servant_->enter(visit, state, inputs, callback, Ice::nullopt, cur);
    } catch (const Ice::UnknownException& e) {
      refused = e.unknown.empty() ? "refused" : e.unknown;
    }
    std::size_t after = p_.runner.activeVisits();
    if (kPrint) {
      std::string ps;
      for (const Param& p : inputs)
        ps += " " + shortText(p.name) + ":" + shortText(p.type) + "=" + shortText(p.json);
      std::fprintf(stderr, "caller %zu: enter(%lld, %s,%s, %s): running %zu -> %zu\n", who, visit,
                   shortText(state).c_str(), ps.c_str(),
                   null  ? "null callback"
                   : own ? "its callback"
                         : "no such callback",
                   before, after);
    }
    if (null || duplicate) {
      if (refused.empty()) {
        violated(null ? "an enter without a callback was not refused"
                      : "an enter of a visit id that still runs was not refused");
      }
      expectRunning(before, 0, "a refused enter changed what runs");
      return;
    }
    if (!refused.empty()) violated("an enter was refused", refused);
    if (early) {
      c.brokenEarly.erase(visit);
      expectRunning(before, 0, "an enter that a break overtook started its visit");
      return;
    }
    if (after == before + 1) {
      c.running[visit] = own;
      return;
    }
    expectRunning(before, 0, "an enter ended or started other visits than its own");
    // Ended at once (an unknown or private state, bad inputs, a state that ends on entry): its
    // reply is on its way.
    if (own) {
      ++c.replies[visit];
      ++c.expected;
    }
  }

  void sendEvent(std::size_t who) {
    Caller& c = callers_[who];
    long long visit = visitId();
    std::string event = pick(kEventNames);
    Params ps = params();
    Ice::Current cur = current(who, "sendEvent");
    std::size_t before = p_.runner.activeVisits();
    bool posted = servant_->sendEvent(visit, event, ps, cur);
    std::size_t after = p_.runner.activeVisits();
    if (kPrint) {
      std::fprintf(stderr, "caller %zu: sendEvent(%lld, %s, %zu params) = %d: running %zu -> %zu\n",
                   who, visit, shortText(event).c_str(), ps.size(), posted ? 1 : 0, before, after);
    }
    auto v = c.running.find(visit);
    if (v == c.running.end()) {
      if (posted) violated("sendEvent posted to a visit that does not run", event);
      expectRunning(before, 0, "sendEvent to a visit that does not run changed what runs");
      return;
    }
    if (after + 1 == before) {
      // The visit ended with the event; its reply is on its way.
      if (!posted) violated("sendEvent ended a visit but said it was over", event);
      if (v->second) {
        ++c.replies[visit];
        ++c.expected;
      }
      c.running.erase(v);
      return;
    }
    expectRunning(before, 0, "sendEvent changed what runs beyond its own visit");
  }

  void breakVisit(std::size_t who) {
    Caller& c = callers_[who];
    long long visit = visitId();
    Ice::Current cur = current(who, "breakVisit");
    std::size_t before = p_.runner.activeVisits();
    servant_->breakVisit(visit, cur);
    if (kPrint) {
      std::fprintf(stderr, "caller %zu: breakVisit(%lld): running %zu -> %zu\n", who, visit, before,
                   p_.runner.activeVisits());
    }
    if (auto v = c.running.find(visit); v != c.running.end()) {
      expectRunning(before, -1, "breakVisit of a running visit did not break it");
      c.running.erase(v);
      return;
    }
    expectRunning(before, 0, "breakVisit of a visit that does not run changed what runs");
    c.brokenEarly.insert(visit);
  }

  // The caller goes away: its connection closes (as when its process dies).
  void close(std::size_t who) {
    Link& l = p_.links[who];
    Caller& c = callers_[who];
    if (!l.con) return;
    auto mine = static_cast<long>(c.running.size());
    std::size_t before = p_.runner.activeVisits();
    l.con->close(Ice::ConnectionClose::Forcefully);
    closed_ = true;
    l = Link{};
    if (kPrint) std::fprintf(stderr, "caller %zu: goes away (%ld visits running)\n", who, mine);
    if (mine > 0) {
      // The servant breaks them on an Ice thread when it sees the connection go.
      auto deadline = Clock::now() + kPatience;
      while (p_.runner.activeVisits() + static_cast<std::size_t>(mine) > before &&
             Clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::microseconds(20));
      }
      expectRunning(before, -mine, "a caller went away and its visits still run");
    }
    // Replies still on their way to it are lost with the connection; the next request of
    // this caller comes over a new one.
    c = Caller{};
  }

  void echo(std::size_t who) {
    Ice::ByteSeq payload(in_.ConsumeIntegralInRange<std::size_t>(0, 4096));
    int replyBytes = in_.ConsumeIntegral<int>();
    const auto asked = static_cast<std::size_t>(std::max(replyBytes, 0));
    if (kPrint)
      std::fprintf(stderr, "caller %zu: echo(%zu bytes, %d)\n", who, payload.size(), replyBytes);
    try {
      Ice::ByteSeq reply = servant_->echo(payload, replyBytes, current(who, "echo"));
      if (asked > kMessageSizeMax) violated("echo made a reply over Ice.MessageSizeMax");
      if (reply.size() != asked) violated("echo answered with another number of bytes than asked");
    } catch (const Ice::MemoryLimitException&) {
      if (asked <= kMessageSizeMax) violated("echo refused a reply that fits in a message");
    }
  }

  void other(std::size_t who) {
    switch (in_.ConsumeIntegralInRange<int>(0, 2)) {
      case 0:
        if (servant_->groupName(current(who, "groupName")) != "O") violated("groupName changed");
        break;
      case 1:
        if (servant_->publicStates(current(who, "publicStates")) != kPublicStates)
          violated("publicStates changed");
        break;
      default:
        servant_->ping(current(who, "ping"));
        break;
    }
  }

  // Breaks what still runs, checks that nothing is left and that the replies arrived, and
  // hands the connections on to the next input without this servant's close callbacks.
  void finish() {
    for (std::size_t who = 0; who < kCallers; ++who) {
      Caller& c = callers_[who];
      for (const auto& [visit, own] : c.running) {
        Ice::Current cur = current(who, "breakVisit");
        std::size_t before = p_.runner.activeVisits();
        servant_->breakVisit(visit, cur);
        expectRunning(before, -1, "breakVisit of a running visit did not break it");
      }
      c.running.clear();
    }
    if (p_.runner.activeVisits() != 0) {
      violated("visits run that no caller can reach",
               std::to_string(p_.runner.activeVisits()) + " of them");
    }
    if (servant_->activeVisits() != 0) {
      violated("the servant counts visits that ended or were broken",
               std::to_string(servant_->activeVisits()));
    }
    p_.runner.breakAll();

    // The replies: each one expected on a connection still open has arrived, none other.
    std::size_t expected = 0;
    std::map<const Ice::Connection*, Caller*> byCon;
    for (std::size_t who = 0; who < kCallers; ++who) {
      if (!p_.links[who].con) continue;
      expected += callers_[who].expected;
      byCon[p_.links[who].con.get()] = &callers_[who];
    }
    std::size_t counted = 0;
    auto deadline = Clock::now() + kPatience;
    while (true) {
      for (const Reply& r : p_.wire->recorder->take()) {
        if (!r.error.empty()) violated("a reply's outputs do not decode", r.error);
        if (r.event.empty()) violated("a reply without an event", r.reason);
        auto it = byCon.find(r.con.get());
        if (it == byCon.end()) continue;  // a closed caller's
        if (--it->second->replies[r.visit] < 0) {
          violated("a finished() for a visit that did not end, or a second one",
                   std::to_string(r.visit) + " " + r.event + " " + r.reason);
        }
        ++counted;
      }
      if (counted >= expected || Clock::now() >= deadline) break;
      p_.wire->recorder->waitFor(1, deadline);
    }
    if (counted < expected) {
      violated("a visit ended without its finished() reaching the caller",
               std::to_string(counted) + " of " + std::to_string(expected) + " replies");
    }

    // The next input's servant sets its own close callbacks.
    for (Link& l : p_.links) {
      if (l.con) l.offerer->setCloseCallback(nullptr);
    }
    auto now = Clock::now();
    while (!p_.retired.empty() && p_.retired.front().until < now)
      p_.retired.pop_front();
    if (closed_) p_.retired.push_back({now + std::chrono::seconds(2), servant_});
  }

  FuzzedDataProvider& in_;
  Process& p_;
  std::shared_ptr<scc::wire::OffererServant> servant_;
  Ice::Current base_;
  std::shared_ptr<scc::wire::VisitCallbackPrx> callback_;
  std::shared_ptr<scc::wire::VisitCallbackPrx> noCallback_;
  std::array<Caller, kCallers> callers_{};
  bool closed_ = false;  // a connection closed while this servant served
};

}  // namespace

// -detect_leaks=0 unless the command line says otherwise: the runner frees an ended chart on
// its reaper thread 20 ms after the end, so no input frees what it allocated, and libFuzzer's
// check after each input would rerun every input and scan the heap (1,000 times, then it gives
// up by itself). LeakSanitizer still checks at exit.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  static std::vector<char*> args;
  for (int i = 0; i < *argc; ++i) {
    if (std::string_view((*argv)[i]).starts_with("-detect_leaks=")) return 0;
    args.push_back((*argv)[i]);
  }
  static char flag[] = "-detect_leaks=0";
  args.push_back(flag);
  args.push_back(nullptr);
  *argc = static_cast<int>(args.size()) - 1;
  *argv = args.data();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  FuzzedDataProvider in(bytes, size);
  Input(in).run();
  return 0;
}
