#include "scc/launch/SimRun.h"

#include <charconv>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <set>
#include <typeindex>

#include "scc/launch/SimRecord.h"
#include "scc/launch/SimScenario.h"
#include "scc/runtime/SharedClock.h"
#include "scc/runtime/StatechartClock.h"
#include "scc/sim/units/SimSession.h"
#include "scc/support/Text.h"

namespace scc::launch {

namespace {

// The simulated time for the offerers (--sim-offerers), published after every step.
class ClockShare {
 public:
  ClockShare(sim::World& world, std::unique_ptr<runtime::SharedClockWriter> writer)
      : world_(world), writer_(std::move(writer)) {
    writer_->publish(simTime(world_.time()));
    id_ =
        world_.onStep([w = writer_.get()](const sim::Snapshot& s) { w->publish(simTime(s.time)); });
  }
  ~ClockShare() { world_.removeOnStep(id_); }
  ClockShare(const ClockShare&) = delete;
  ClockShare& operator=(const ClockShare&) = delete;
  [[nodiscard]] int fd() const { return writer_->fd(); }

 private:
  static runtime::StatechartDuration simTime(double seconds) {
    return std::chrono::duration_cast<runtime::StatechartDuration>(
        std::chrono::duration<double>(seconds));
  }
  sim::World& world_;
  std::unique_ptr<runtime::SharedClockWriter> writer_;
  int id_ = 0;
};

// With --scenario, only the components the scenario starts resolve a Proxy; a state using
// another one fails naming its proxy key.
class ScenarioComponents : public runtime::ComponentDirectory {
 public:
  ScenarioComponents(const sim::SimSession& session, std::set<std::type_index> started)
      : session_(session), started_(std::move(started)) {}
  [[nodiscard]] std::shared_ptr<void> find(std::string_view key,
                                           std::type_index type) const override {
    return started_.count(type) != 0 ? session_.find(key, type) : nullptr;
  }

 private:
  const sim::SimSession& session_;
  std::set<std::type_index> started_;
};

class OdeSimRun : public SimRun {
 public:
  explicit OdeSimRun(std::unique_ptr<sim::SimSession> session) : session_(std::move(session)) {}
  [[nodiscard]] const runtime::ComponentDirectory* components() const override {
    if (scenario_) return scenario_.get();
    return session_.get();
  }
  void limitTo(std::set<std::type_index> started) {
    scenario_ = std::make_unique<ScenarioComponents>(*session_, std::move(started));
  }
  void record(std::unique_ptr<SimRecord> record) { record_ = std::move(record); }
  [[nodiscard]] runtime::ConditionService& conditions() override { return session_->conditions(); }
  [[nodiscard]] const runtime::LocalConditionHandler& conditionHandler() const override {
    return session_->conditions();
  }
  bool shareClock(std::string& error) override {
    auto writer = runtime::SharedClockWriter::create(error);
    if (!writer) return false;
    clock_ = std::make_unique<ClockShare>(session_->world(), std::move(writer));
    // Before the offerers start (and before the Ice threads that could read the environment).
    setenv(runtime::kSharedClockEnv, std::to_string(clock_->fd()).c_str(), 1);
    return true;
  }
  void attach(runtime::Statechart& chart) override {
    chart.setConditionService(&session_->conditions());
    chart.setDatafieldSource(&session_->conditions());
  }
  void pause() override { session_->simulation().pause(); }
  void resume() override { session_->simulation().resume(); }
  void stop() override {
    runtime::setStatechartClock({});  // wall time again before the simulated time stops
    session_->stop();
    record_.reset();  // the last rows are on disk when scc run ends
    if (std::exception_ptr e = session_->simulation().error()) {
      try {
        std::rethrow_exception(e);
      } catch (const std::exception& x) {
        std::cerr << "scc run: the simulation stopped: " << x.what() << '\n';
      }
    }
  }
  void report(std::ostream& out) override { out << session_->stateReport(); }
  [[nodiscard]] SimEndState endState() const override {
    const sim::SimState s = session_->state();
    // A float as the double of its shortest decimal form: 0.0175, not 0.017499999701976776.
    auto decimal = [](float v) {
      char text[32];
      char* end = std::to_chars(text, text + sizeof text - 1, v).ptr;
      *end = '\0';
      return std::strtod(text, nullptr);
    };
    auto point = [&](const Eigen::Vector3f& p) {
      return SimEndState::Point{decimal(p.x()), decimal(p.y()), decimal(p.z())};
    };
    SimEndState out;
    out.time = s.time;
    if (s.holonomic)
      out.platform =
          SimEndState::Point{decimal(s.platformX), decimal(s.platformY), decimal(s.platformYaw)};
    for (const auto& [name, angle] : s.joints)
      out.joints.emplace_back(name, decimal(angle));
    for (const auto& [name, position] : s.tcps)
      out.tcps.emplace_back(name, point(position));
    for (const auto& o : s.objects)
      out.objects.emplace_back(o.name, point(o.position));
    return out;
  }

 private:
  std::unique_ptr<sim::SimSession> session_;
  std::unique_ptr<ScenarioComponents> scenario_;
  std::unique_ptr<SimRecord> record_;  // declared after the session: unregisters first
  std::unique_ptr<ClockShare> clock_;  // so does this
};

}  // namespace

std::unique_ptr<SimRun> SimRun::start(const RunOptions& options, std::string& error) {
  std::optional<SimScenario> scenario;
  if (options.scenario) {
    auto loaded = loadSimScenario(*options.scenario);
    if (!loaded) {
      error = loaded.error().message;
      return nullptr;
    }
    scenario = std::move(*loaded);
  }
  std::optional<std::string> robot = options.robot;
  if (scenario && !options.scene && !robot) {
    if (scenario->robotFile.empty()) {
      error = *options.scenario +
              ": names no robot: give --scene or --robot, or set "
              "ArmarX.KinematicUnitSimulation.RobotFileName in the scenario's "
              "config/KinematicUnitSimulation.cfg";
      return nullptr;
    }
    robot = scenario->robotFile;
  }
  if (!options.scene && !robot) {
    if (options.simSpeed) error = "--sim-speed needs a simulated robot (--scene or --robot)";
    if (options.simRecord) error = "--sim-record needs a simulated robot (--scene or --robot)";
    return nullptr;
  }
  if (options.scene && robot) {
    error = "--scene and --robot exclude each other (a scene names its robot)";
    return nullptr;
  }
  double speed = 1.0;
  if (options.simSpeed) {
    auto parsed = sim::parseSimSpeed(*options.simSpeed);
    if (!parsed) {
      error = parsed.error().message;
      return nullptr;
    }
    speed = *parsed;
  }
  sim::Scene scene = sim::Scene::robotOnly(robot.value_or(""));
  if (options.scene) {
    auto loaded = sim::Scene::load(*options.scene);
    if (!loaded) {
      error = loaded.error().message;
      return nullptr;
    }
    scene = std::move(*loaded);
  }
  auto session = sim::SimSession::open(scene, speed);
  if (!session) {
    error = session.error().message;
    return nullptr;
  }
  std::cout << "sim: " << (*session)->summary() << '\n';
  std::unique_ptr<SimRecord> record;
  if (options.simRecord) {
    record = SimRecord::open((*session)->world(), *options.simRecord, error);
    if (!record) return nullptr;
  }
  // Grasps and releases as they happen: the run's story in simulated time. The stream is only
  // written by the stepping thread until the simulation stops.
  (*session)->logGrasps([](const std::string& line) { std::cout << "sim: " << line << std::endl; });
  (*session)->start();
  // Timeouts run on simulated time (runtime/StatechartClock.h): meaningful at any --sim-speed.
  runtime::setStatechartClock([world = &(*session)->world()] {
    return std::chrono::duration_cast<runtime::StatechartDuration>(
        std::chrono::duration<double>(world->time()));
  });
  auto run = std::make_unique<OdeSimRun>(std::move(*session));
  run->record(std::move(record));
  if (scenario) {
    std::cout << "sim: scenario " << scenario->name << ": " << join(scenario->applications, ", ")
              << '\n';
    run->limitTo(scenario->components);
  }
  return run;
}

}  // namespace scc::launch
