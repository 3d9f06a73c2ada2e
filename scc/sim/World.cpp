#include "scc/sim/World.h"

#include <cmath>
#include <stdexcept>

#include "scc/sim/OdeLibrary.h"
#include "scc/sim/OdePhysics.h"

namespace scc::sim {

namespace {

float finite(float value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + ": not a finite number");
  return value;
}

void checkPose(const Eigen::Matrix4f& pose, const std::string& what) {
  if (!pose.allFinite()) throw std::invalid_argument(what + ": the pose is not finite");
  const Eigen::Matrix3f r = pose.topLeftCorner<3, 3>();
  if (!(r.transpose() * r).isApprox(Eigen::Matrix3f::Identity(), 1e-3f) || r.determinant() < 0)
    throw std::invalid_argument(what + ": the pose's rotation is not a rotation matrix");
}

void checkSize(const Eigen::Vector3f& size, const std::string& what) {
  if (!size.allFinite() || size.minCoeff() <= 0)
    throw std::invalid_argument(what + ": sizes must be positive (mm)");
}

}  // namespace

World::World(const WorldOptions& options) : options_(options) {
  if (!(options.stepSize > 0) || !std::isfinite(options.stepSize))
    throw std::invalid_argument("WorldOptions.stepSize must be positive");
  auto lock = lockOde();
  physics_ = std::make_unique<OdePhysics>(options_);
  physics_->fillSnapshot(back_);
  front_ = back_;
  callbacks_ = std::make_shared<const std::vector<std::pair<int, StepCallback>>>();
}

World::~World() {
  auto lock = lockOde();
  physics_.reset();
}

// ---- setup ----

void World::addRobot(const RobotModel& model, const Eigen::Matrix4f& basePose,
                     const JointValues& initialAngles) {
  addRobot(std::make_shared<const RobotModel>(model), basePose, initialAngles);
}

void World::addRobot(std::shared_ptr<const RobotModel> model, const Eigen::Matrix4f& basePose,
                     const JointValues& initialAngles) {
  if (!model) throw std::invalid_argument("addRobot: no model");
  if (robot_)
    throw std::logic_error("addRobot: this world has a robot already ('" + robot_->name() + "')");
  if (stepped_) throw std::logic_error("addRobot: the world has been stepped already");
  checkPose(basePose, "addRobot");
  for (const auto& [name, value] : initialAngles) {
    const auto j = model->jointIndex(name);
    if (!j || !model->joints()[std::size_t(*j)].movable())
      throw std::invalid_argument("addRobot: robot '" + model->name() + "' has no movable joint '" +
                                  name + "'");
    finite(value, "addRobot: initial angle of '" + name + "'");
  }
  {
    auto lock = lockOde();
    physics_->addRobot(model, Eigen::Isometry3f(basePose), initialAngles);
    physics_->fillSnapshot(back_);
  }
  const auto& movable = model->movableJoints();
  for (std::size_t s = 0; s < movable.size(); ++s)
    jointSlots_[model->joints()[std::size_t(movable[s])].name] = int(s);
  robot_ = std::move(model);
  std::lock_guard lock(snapshotMutex_);
  front_ = back_;
}

std::shared_ptr<const RobotModel> World::robot() const {
  return robot_;
}

// ---- objects ----

void World::addTable(const std::string& name, const Eigen::Vector3f& size,
                     const Eigen::Matrix4f& pose) {
  checkSize(size, "addTable '" + name + "'");
  checkPose(pose, "addTable '" + name + "'");
  if (name.empty()) throw std::invalid_argument("addTable: empty name");
  std::lock_guard lock(commandMutex_);
  if (!objectNames_.insert(name).second)
    throw std::invalid_argument("addTable: an object '" + name + "' exists already");
  pending_.push_back(
      [=](OdePhysics& p) { p.addObject(name, size, 0, true, Eigen::Isometry3f(pose)); });
}

void World::addBox(const std::string& name, const Eigen::Vector3f& size, float massKg,
                   const Eigen::Matrix4f& pose) {
  checkSize(size, "addBox '" + name + "'");
  checkPose(pose, "addBox '" + name + "'");
  if (name.empty()) throw std::invalid_argument("addBox: empty name");
  if (!std::isfinite(massKg) || massKg <= 0)
    throw std::invalid_argument("addBox '" + name + "': the mass must be positive");
  std::lock_guard lock(commandMutex_);
  if (!objectNames_.insert(name).second)
    throw std::invalid_argument("addBox: an object '" + name + "' exists already");
  pending_.push_back(
      [=](OdePhysics& p) { p.addObject(name, size, massKg, false, Eigen::Isometry3f(pose)); });
}

void World::setObjectPose(const std::string& name, const Eigen::Matrix4f& pose) {
  checkPose(pose, "setObjectPose '" + name + "'");
  std::lock_guard lock(commandMutex_);
  if (!objectNames_.count(name))
    throw std::invalid_argument("setObjectPose: no object '" + name + "'");
  pending_.push_back([=](OdePhysics& p) { p.setObjectPose(name, Eigen::Isometry3f(pose)); });
}

void World::removeObject(const std::string& name) {
  std::lock_guard lock(commandMutex_);
  if (!objectNames_.erase(name))
    throw std::invalid_argument("removeObject: no object '" + name + "'");
  pending_.push_back([=](OdePhysics& p) { p.removeObject(name); });
}

void World::setExternalForce(const std::string& name, const Eigen::Vector3f& force) {
  if (!force.allFinite())
    throw std::invalid_argument("setExternalForce '" + name + "': the force is not finite");
  std::lock_guard lock(commandMutex_);
  const bool isLink = robot_ && robot_->linkIndex(name).has_value();
  if (!isLink && !objectNames_.count(name))
    throw std::invalid_argument("setExternalForce: no robot link or object '" + name + "'");
  pending_.push_back([=](OdePhysics& p) { p.setExternalForce(name, force); });
}

bool World::hasObject(const std::string& name) const {
  std::lock_guard lock(commandMutex_);
  return objectNames_.count(name) > 0;
}

std::vector<std::string> World::objectNames() const {
  std::lock_guard lock(commandMutex_);
  return {objectNames_.begin(), objectNames_.end()};
}

// ---- robot commands ----

int World::movableJoint(const std::string& name) const {
  if (!robot_) throw std::logic_error("the world has no robot");
  const auto it = jointSlots_.find(name);
  if (it == jointSlots_.end())
    throw std::invalid_argument("robot '" + robot_->name() + "' has no movable joint '" + name +
                                "'");
  return it->second;
}

int World::hand(const std::string& name) const {
  if (!robot_) throw std::logic_error("the world has no robot");
  const auto& hands = robot_->hands();
  const auto it = hands.find(name);
  if (it == hands.end())
    throw std::invalid_argument("robot '" + robot_->name() + "' has no hand '" + name + "'");
  return int(std::distance(hands.begin(), it));
}

void World::requirePlatform() const {
  if (!robot_) throw std::logic_error("the world has no robot");
  if (robot_->platform().type != Platform::Type::Holonomic)
    throw std::logic_error("robot '" + robot_->name() +
                           "' has a fixed base, not a holonomic platform");
}

void World::enqueue(Command command) {
  std::lock_guard lock(commandMutex_);
  pending_.push_back(std::move(command));
}

void World::setJointModes(const std::map<std::string, JointMode>& modes) {
  std::vector<std::pair<int, JointMode>> resolved;
  for (const auto& [name, mode] : modes)
    resolved.emplace_back(movableJoint(name), mode);
  enqueue([resolved = std::move(resolved)](OdePhysics& p) {
    for (const auto& [slot, mode] : resolved)
      p.setJointMode(slot, mode);
  });
}

void World::setJointTargets(const std::map<std::string, float>& angles) {
  std::vector<std::pair<int, float>> resolved;
  for (const auto& [name, value] : angles)
    resolved.emplace_back(movableJoint(name), finite(value, "target of '" + name + "'"));
  enqueue([resolved = std::move(resolved)](OdePhysics& p) {
    for (const auto& [slot, value] : resolved)
      p.setJointTarget(slot, value);
  });
}

void World::setJointVelocities(const std::map<std::string, float>& velocities) {
  std::vector<std::pair<int, float>> resolved;
  for (const auto& [name, value] : velocities)
    resolved.emplace_back(movableJoint(name), finite(value, "velocity of '" + name + "'"));
  enqueue([resolved = std::move(resolved)](OdePhysics& p) {
    for (const auto& [slot, value] : resolved)
      p.setJointVelocity(slot, value);
  });
}

void World::setJointTorques(const std::map<std::string, float>& torques) {
  std::vector<std::pair<int, float>> resolved;
  for (const auto& [name, value] : torques)
    resolved.emplace_back(movableJoint(name), finite(value, "torque of '" + name + "'"));
  enqueue([resolved = std::move(resolved)](OdePhysics& p) {
    for (const auto& [slot, value] : resolved)
      p.setJointTorque(slot, value);
  });
}

void World::setPlatformVelocity(float vx, float vy, float omega) {
  requirePlatform();
  finite(vx, "platform vx");
  finite(vy, "platform vy");
  finite(omega, "platform omega");
  enqueue([=](OdePhysics& p) { p.setPlatformVelocity(vx, vy, omega); });
}

void World::setPlatformTarget(float x, float y, float yaw) {
  requirePlatform();
  finite(x, "platform target x");
  finite(y, "platform target y");
  finite(yaw, "platform target yaw");
  enqueue([=](OdePhysics& p) { p.setPlatformTarget(x, y, yaw); });
}

void World::stopPlatform() {
  requirePlatform();
  enqueue([](OdePhysics& p) { p.stopPlatform(); });
}

void World::openHand(const std::string& name) {
  const int h = hand(name);
  enqueue([h](OdePhysics& p) { p.setHand(h, HandState::Command::Open, -1); });
}

void World::closeHand(const std::string& name) {
  const int h = hand(name);
  enqueue([h](OdePhysics& p) { p.setHand(h, HandState::Command::Closed, -1); });
}

void World::setHandShape(const std::string& name, const std::string& shape) {
  const int h = hand(name);
  if (shape == "Open") return openHand(name);
  if (shape == "Closed") return closeHand(name);
  const auto& shapes = robot_->hands().at(name).shapes;
  const auto it = shapes.find(shape);
  if (it == shapes.end()) {
    std::string known = "Open, Closed";
    for (const auto& [s, values] : shapes)
      known += ", " + s;
    throw std::invalid_argument("hand '" + name + "' has no shape '" + shape + "' (it has " +
                                known + ")");
  }
  const int index = int(std::distance(shapes.begin(), it));
  enqueue([h, index](OdePhysics& p) { p.setHand(h, HandState::Command::Shape, index); });
}

// ---- stepping ----

void World::step(int count) {
  steppingThread_.store(std::this_thread::get_id());
  std::vector<Command> commands;
  for (int i = 0; i < count; ++i) {
    {
      std::lock_guard lock(commandMutex_);
      if (!pending_.empty()) commands.swap(pending_);
    }
    {
      auto lock = lockOde();
      for (Command& command : commands)
        command(*physics_);
      physics_->step();
      physics_->fillSnapshot(back_);
    }
    commands.clear();
    stepped_ = true;
    {
      std::lock_guard lock(snapshotMutex_);
      front_ = back_;
    }
    steps_.store(back_.step);  // after publishing: time() >= t implies snapshot() shows t
    // The run lock is taken before the list is read, so removeOnStep can wait for a round that
    // might still hold the removed callback.
    std::lock_guard run(callbackRunMutex_);
    std::shared_ptr<const std::vector<std::pair<int, StepCallback>>> callbacks;
    {
      std::lock_guard lock(callbackMutex_);
      callbacks = callbacks_;
    }
    for (const auto& [id, callback] : *callbacks)
      callback(back_);
  }
}

double World::time() const {
  return double(steps_.load()) * options_.stepSize;
}

// ---- state ----

Snapshot World::snapshot() const {
  std::lock_guard lock(snapshotMutex_);
  return front_;
}

void World::readSnapshot(const std::function<void(const Snapshot&)>& reader) const {
  std::lock_guard lock(snapshotMutex_);
  reader(front_);
}

int World::onStep(StepCallback callback) {
  if (!callback) throw std::invalid_argument("onStep: empty callback");
  std::lock_guard lock(callbackMutex_);
  auto list = std::make_shared<std::vector<std::pair<int, StepCallback>>>(*callbacks_);
  const int id = nextCallbackId_++;
  list->emplace_back(id, std::move(callback));
  callbacks_ = std::move(list);
  return id;
}

void World::removeOnStep(int id) {
  {
    std::lock_guard lock(callbackMutex_);
    auto list = std::make_shared<std::vector<std::pair<int, StepCallback>>>(*callbacks_);
    std::erase_if(*list, [id](const auto& entry) { return entry.first == id; });
    callbacks_ = std::move(list);
  }
  if (steppingThread_.load() != std::this_thread::get_id()) {
    std::lock_guard wait(callbackRunMutex_);
  }
}

}  // namespace scc::sim
