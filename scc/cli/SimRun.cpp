#include "scc/cli/SimRun.h"

#include <iostream>

#include "sim_ode/units/SimSession.h"

namespace scc::cli {

namespace {

class OdeSimRun : public SimRun {
 public:
  explicit OdeSimRun(std::unique_ptr<sim::SimSession> session) : session_(std::move(session)) {}
  [[nodiscard]] const runtime::ComponentDirectory* components() const override {
    return session_.get();
  }
  void attach(runtime::Statechart& chart) override {
    chart.setConditionService(&session_->conditions());
    chart.setDatafieldSource(&session_->conditions());
  }
  void stop() override {
    session_->stop();
    if (std::exception_ptr e = session_->simulation().error()) {
      try {
        std::rethrow_exception(e);
      } catch (const std::exception& x) {
        std::cerr << "scc run: the simulation stopped: " << x.what() << '\n';
      }
    }
  }
  void report(std::ostream& out) override { out << session_->stateReport(); }

 private:
  std::unique_ptr<sim::SimSession> session_;
};

}  // namespace

std::unique_ptr<SimRun> SimRun::start(const RunOptions& options, std::string& error) {
  if (!options.scene && !options.robot) {
    if (options.simSpeed) error = "--sim-speed needs a simulated robot (--scene or --robot)";
    return nullptr;
  }
  if (options.scene && options.robot) {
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
  sim::Scene scene = sim::Scene::robotOnly(options.robot.value_or(""));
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
  // Grasps and releases as they happen: the run's story in simulated time. The stream is only
  // written by the stepping thread until the simulation stops.
  (*session)->logGrasps([](const std::string& line) { std::cout << "sim: " << line << std::endl; });
  (*session)->start();
  return std::make_unique<OdeSimRun>(std::move(*session));
}

}  // namespace scc::cli
