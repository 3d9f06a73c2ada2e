#include "scc/sim/units/SimSession.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace scc::sim {

namespace {

std::string fixed(float v, int digits) {
  if (std::abs(v) < 0.5f * std::pow(10.0f, float(-digits))) v = 0;  // no "-0.0"
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, double(v));
  return buffer;
}

}  // namespace

Expected<std::unique_ptr<SimSession>> SimSession::open(const Scene& scene, double speed) {
  auto model = RobotModel::load(scene.robot);
  if (!model) return model.error();
  auto s = std::unique_ptr<SimSession>(new SimSession());
  const std::string where = scene.file.empty() ? scene.robot.string() : scene.file.string();
  try {
    WorldOptions options;
    options.seed = scene.seed;
    s->world_ = std::make_unique<World>(options);
    s->world_->addRobot(std::make_shared<const RobotModel>(std::move(*model)), scene.basePose,
                        scene.initialJoints);
    for (const SceneBox& t : scene.tables)
      s->world_->addTable(t.name, t.size, t.pose);
    for (const SceneBox& b : scene.boxes)
      s->world_->addBox(b.name, b.size, b.mass, b.pose);
    s->world_->step();  // the objects exist from here on, so the observers can declare them
    s->pushes_ = std::make_unique<PushScript>(*s->world_, scene.pushes);
    const Snapshot first = s->world_->snapshot();
    for (std::size_t i = 0; i < first.layout->objects.size(); ++i)
      if (!first.layout->objectIsStatic[i])
        s->startPositions_[first.layout->objects[i]] = first.objectPoses[i].topRightCorner<3, 1>();
    s->simulation_ = std::make_unique<Simulation>(*s->world_, speed);
  } catch (const std::exception& e) {  // unknown joints, overlapping names, bad sizes
    return Error{where + ": " + e.what()};
  }
  s->conditions_ = std::make_unique<runtime::LocalConditionHandler>();
  World& w = *s->world_;
  s->kinematicUnit_ = std::make_shared<SimKinematicUnit>(w);
  s->kinematicObserver_ = std::make_shared<SimKinematicUnitObserver>(w);
  s->handUnit_ = std::make_shared<SimHandUnit>(w);
  s->platformUnit_ = std::make_shared<SimPlatformUnit>(w);
  s->robotState_ = std::make_shared<SimRobotStateComponent>(w);
  s->objectObserver_ = std::make_shared<SimObjectMemoryObserver>(w);
  s->simulator_ = std::make_shared<SimSimulator>(w);
  s->tcpUnit_ = std::make_shared<SimTCPControlUnit>(w, s->kinematicUnit_);
  s->forceTorqueObserver_ = std::make_shared<SimForceTorqueObserver>(w);
  s->conditions_->addObserver(s->kinematicObserver_->observer());
  s->conditions_->addObserver(s->objectObserver_->observer());
  s->conditions_->addObserver(s->forceTorqueObserver_->observer());
  return s;
}

SimSession::~SimSession() {
  if (simulation_) simulation_->stop();
  if (graspLog_ != 0) world_->removeOnStep(graspLog_);
  // Observers unregister their step callbacks before the world goes.
  kinematicObserver_.reset();
  objectObserver_.reset();
  forceTorqueObserver_.reset();
  tcpUnit_.reset();
}

// The pointer is converted to the interface first: getComponent casts the void pointer back to
// exactly that type.
template <typename Interface, typename T>
std::shared_ptr<void> as(const std::shared_ptr<T>& component) {
  return std::shared_ptr<Interface>(component);
}

std::shared_ptr<void> SimSession::find(std::string_view, std::type_index type) const {
  using namespace components;
  if (type == typeid(KinematicUnit)) return as<KinematicUnit>(kinematicUnit_);
  if (type == typeid(KinematicUnitObserver)) return as<KinematicUnitObserver>(kinematicObserver_);
  if (type == typeid(HandUnit)) return as<HandUnit>(handUnit_);
  if (type == typeid(RobotStateComponent)) return as<RobotStateComponent>(robotState_);
  if (type == typeid(ObjectMemoryObserver)) return as<ObjectMemoryObserver>(objectObserver_);
  if (type == typeid(Simulator)) return as<Simulator>(simulator_);
  if (type == typeid(TCPControlUnit)) return as<TCPControlUnit>(tcpUnit_);
  if (type == typeid(ForceTorqueObserver)) return as<ForceTorqueObserver>(forceTorqueObserver_);
  if (type == typeid(PlatformUnit) && world_->robot()->platform().type == Platform::Type::Holonomic)
    return as<PlatformUnit>(platformUnit_);
  return nullptr;
}

void SimSession::logGrasps(std::function<void(const std::string&)> log) {
  held_.assign(world_->robot()->hands().size(), "");
  graspLog_ = world_->onStep([this, log = std::move(log)](const Snapshot& s) {
    for (std::size_t h = 0; h < s.hands.size() && h < held_.size(); ++h) {
      const int index = s.hands[h].attachedObject;
      const std::string now = index >= 0 ? s.layout->objects[std::size_t(index)] : "";
      if (now == held_[h]) continue;
      const std::string& object = now.empty() ? held_[h] : now;
      const auto pose = s.objectPose(object);
      std::string line = "t=" + fixed(float(s.time), 3) + " s: " + s.layout->hands[h] +
                         (now.empty() ? " released " : " grasped ") + object;
      if (pose)
        line += " at (" + fixed((*pose)(0, 3), 1) + ", " + fixed((*pose)(1, 3), 1) + ", " +
                fixed((*pose)(2, 3), 1) + ") mm";
      held_[h] = now;
      log(line);
    }
  });
}

std::string SimSession::summary() const {
  const RobotModel& m = *world_->robot();
  std::ostringstream out;
  out << "robot " << m.name() << " (" << m.movableJoints().size() << " joints, " << m.hands().size()
      << " hand" << (m.hands().size() == 1 ? "" : "s") << ")";
  for (const auto& [name, p] : startPositions_)
    out << "; " << name << " at (" << fixed(p.x(), 1) << ", " << fixed(p.y(), 1) << ", "
        << fixed(p.z(), 1) << ") mm";
  const double speed = simulation_->speed();
  out << "; sim speed " << (std::isinf(speed) ? std::string("max") : fixed(float(speed), 1))
      << ", 1 kHz";
  return out.str();
}

SimState SimSession::state() const {
  const Snapshot s = world_->snapshot();
  SimState out;
  out.time = s.time;
  out.holonomic = world_->robot()->platform().type == Platform::Type::Holonomic;
  out.platformX = s.platform.x;
  out.platformY = s.platform.y;
  out.platformYaw = s.platform.yaw;
  for (std::size_t i = 0; i < s.layout->joints.size(); ++i)
    out.joints.emplace_back(s.layout->joints[i], s.jointAngles[i]);
  for (const auto& [name, tcp] : world_->robot()->tcps()) {
    const Eigen::Matrix4f p = s.linkPoses[std::size_t(tcp.link)] * tcp.offset.matrix();
    out.tcps.emplace_back(name, p.topRightCorner<3, 1>());
  }
  for (std::size_t i = 0; i < s.layout->objects.size(); ++i) {
    if (s.layout->objectIsStatic[i]) continue;
    SimState::Object o{s.layout->objects[i], s.objectPoses[i].topRightCorner<3, 1>(), {}};
    const auto start = startPositions_.find(o.name);
    if (start != startPositions_.end()) o.moved = (o.position - start->second).norm();
    out.objects.push_back(std::move(o));
  }
  return out;
}

std::string SimSession::stateReport() const {
  const SimState s = state();
  std::ostringstream out;
  auto at = [](const Eigen::Vector3f& p) {
    return "(" + fixed(p.x(), 1) + ", " + fixed(p.y(), 1) + ", " + fixed(p.z(), 1) + ") mm";
  };
  out << "sim: time " << fixed(float(s.time), 3) << " s\n";
  if (s.holonomic)
    out << "sim: platform at (" << fixed(s.platformX, 1) << ", " << fixed(s.platformY, 1)
        << ") mm, yaw " << fixed(s.platformYaw, 3) << " rad\n";
  for (const auto& [name, angle] : s.joints)
    out << "sim: joint " << name << " = " << fixed(angle, 3) << '\n';
  for (const auto& [name, position] : s.tcps)
    out << "sim: tcp " << name << " at " << at(position) << '\n';
  for (const SimState::Object& o : s.objects) {
    out << "sim: object " << o.name << " at " << at(o.position);
    if (o.moved) out << ", moved " << fixed(*o.moved, 1) << " mm";
    out << '\n';
  }
  return out.str();
}

}  // namespace scc::sim
