#include "scc/sim/OdePhysics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "scc/sim/OdeFrames.h"

namespace scc::sim {

namespace {

using odeframes::kBase;
using odeframes::kMetrePerMm;
using odeframes::kObject;
using odeframes::kRobot;
using odeframes::kStatic;
using odeframes::poseOf;
using odeframes::setBodyPose;
using odeframes::setGeomPose;
using odeframes::toApi;
using odeframes::toOde;
using odeframes::toSi;
using odeframes::vec;

constexpr int kMaxContacts = 4;  // per geom pair: enough for a box resting on a face
// A free object slower than this for kRestSteps steps in a row is at rest (auto-disable).
constexpr double kRestLinear = 0.002, kRestAngular = 0.02;  // m/s, rad/s
constexpr int kRestSteps = 50;

double yawOf(const Eigen::Matrix3d& r) {
  return std::atan2(r(1, 0), r(0, 0));
}

double wrapAngle(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

}  // namespace

OdePhysics::OdePhysics(const WorldOptions& options) : options_(options) {
  world_ = dWorldCreate();
  const Eigen::Vector3d g = options.gravity.cast<double>() * kMetrePerMm;
  dWorldSetGravity(world_, g.x(), g.y(), g.z());
  // A little constraint softness keeps quickstep stable with light fingers on heavy arms.
  dWorldSetERP(world_, 0.2);
  dWorldSetCFM(world_, 1e-7);
  dWorldSetQuickStepNumIterations(world_, std::max(1, options.solverIterations));
  dWorldSetQuickStepW(world_, options.overRelaxation);
  dWorldSetContactMaxCorrectingVel(world_, 0.5);
  dWorldSetContactSurfaceLayer(world_, 0.0005);
  dWorldSetAutoDisableFlag(world_, 0);
  space_ = dHashSpaceCreate(nullptr);
  dHashSpaceSetLevels(space_, -5, 2);  // cells from 3 cm to 4 m
  contacts_ = dJointGroupCreate(0);
  random_ = options.seed;
  if (options.groundPlane) {
    ground_ = dCreatePlane(space_, 0, 0, 1, 0);
    groundTag_.kind = GeomTag::Kind::Static;
    dGeomSetData(ground_, &groundTag_);
    dGeomSetCategoryBits(ground_, kStatic);
    dGeomSetCollideBits(ground_, kObject | kRobot);
  }
}

OdePhysics::~OdePhysics() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // and the geoms in it
  dWorldDestroy(world_);  // and the bodies and joints in it
}

// ---- objects ----

void OdePhysics::addObject(const std::string& name, const Eigen::Vector3f& size, float massKg,
                           bool isStatic, const Eigen::Isometry3f& pose) {
  auto object = std::make_unique<Object>();
  object->name = name;
  object->isStatic = isStatic;
  const Eigen::Vector3d s = size.cast<double>() * kMetrePerMm;
  object->geom = dCreateBox(space_, s.x(), s.y(), s.z());
  object->tag.kind = isStatic ? GeomTag::Kind::Static : GeomTag::Kind::Object;
  object->tag.object = object.get();
  dGeomSetData(object->geom, &object->tag);
  if (isStatic) {
    setGeomPose(object->geom, toSi(pose));
    dGeomSetCategoryBits(object->geom, kStatic);
    dGeomSetCollideBits(object->geom, kObject | kRobot);
  } else {
    object->body = dBodyCreate(world_);
    dMass dm;
    dMassSetBoxTotal(&dm, massKg, s.x(), s.y(), s.z());
    dBodySetMass(object->body, &dm);
    dGeomSetBody(object->geom, object->body);
    setBodyPose(object->body, toSi(pose));
    // A resting object leaves the solver (ODE's auto-disable): an iterative solver that stops
    // short would let it creep on its table, and its contacts' rows cost time. ODE wakes it when
    // an enabled body touches it; commands that move things wake it too (wakeObjects). Robot
    // bodies keep the world's default: never disabled.
    dBodySetAutoDisableFlag(object->body, 1);
    dBodySetAutoDisableLinearThreshold(object->body, kRestLinear);
    dBodySetAutoDisableAngularThreshold(object->body, kRestAngular);
    dBodySetAutoDisableSteps(object->body, kRestSteps);
    dBodySetAutoDisableTime(object->body, 0);
    dGeomSetCategoryBits(object->geom, kObject);
    dGeomSetCollideBits(object->geom, kStatic | kObject | kRobot | kBase);
  }
  objects_.push_back(std::move(object));
  wakeObjects();  // a new box may overlap or support a resting one
  layoutDirty_ = true;
}

void OdePhysics::wakeObjects() {
  for (auto& o : objects_)
    if (o->body) dBodyEnable(o->body);
}

OdePhysics::Object& OdePhysics::object(const std::string& name) {
  for (auto& o : objects_)
    if (o->name == name) return *o;
  throw std::out_of_range("no object '" + name + "'");  // World checks names before queuing
}

void OdePhysics::setObjectPose(const std::string& name, const Eigen::Isometry3f& pose) {
  Object& o = object(name);
  if (o.heldBy >= 0) release(hands_[std::size_t(o.heldBy)]);
  if (o.body) {
    setBodyPose(o.body, toSi(pose));
    dBodySetLinearVel(o.body, 0, 0, 0);
    dBodySetAngularVel(o.body, 0, 0, 0);
  } else {
    setGeomPose(o.geom, toSi(pose));
  }
  wakeObjects();  // what rested on it (or where it went) must fall or be pushed
}

void OdePhysics::removeObject(const std::string& name) {
  Object& o = object(name);
  if (o.heldBy >= 0) release(hands_[std::size_t(o.heldBy)]);
  dGeomDestroy(o.geom);
  if (o.body) dBodyDestroy(o.body);
  objects_.erase(
      std::find_if(objects_.begin(), objects_.end(), [&](const auto& p) { return p.get() == &o; }));
  wakeObjects();  // what rested on it must fall
  layoutDirty_ = true;
}

// ---- commands ----

void OdePhysics::setJointMode(int slot, JointMode mode) {
  JointSlot& j = joints_[std::size_t(slot)];
  if (j.mode == mode) return;
  j.mode = mode;
  j.target = j.q;
  j.velocity = 0;
  j.torque = 0;
}

void OdePhysics::setJointTarget(int slot, float target) {
  JointSlot& j = joints_[std::size_t(slot)];
  j.mode = JointMode::Position;
  j.target = target * j.toOde;
}

void OdePhysics::setJointVelocity(int slot, float velocity) {
  JointSlot& j = joints_[std::size_t(slot)];
  j.mode = JointMode::Velocity;
  j.velocity = velocity * j.toOde;
}

void OdePhysics::setJointTorque(int slot, float torque) {
  JointSlot& j = joints_[std::size_t(slot)];
  j.mode = JointMode::Torque;
  j.torque = torque;
}

void OdePhysics::setPlatformVelocity(float vx, float vy, float omega) {
  platformMode_ = PlatformMode::Velocity;
  platformCommand_ = Eigen::Vector3d(vx * kMetrePerMm, vy * kMetrePerMm, omega);
}

void OdePhysics::setPlatformTarget(float x, float y, float yaw) {
  platformMode_ = PlatformMode::Target;
  platformTarget_ = Eigen::Vector3d(x * kMetrePerMm, y * kMetrePerMm, yaw);
}

void OdePhysics::stopPlatform() {
  platformMode_ = PlatformMode::Idle;
  platformCommand_.setZero();
}

void OdePhysics::setHand(int index, HandState::Command command, int shape) {
  HandSlot& hand = hands_[std::size_t(index)];
  hand.command = command;
  hand.shape = command == HandState::Command::Shape ? shape : -1;
  hand.commandTime = time_;
  hand.closed = false;
  if (command == HandState::Command::Open) release(hand);
  const std::vector<float>& values =
      command == HandState::Command::Open ? hand.hand->open
      : command == HandState::Command::Closed
          ? hand.hand->closed
          : hand.hand->shapes.at(hand.shapeNames[std::size_t(shape)]);
  for (std::size_t f = 0; f < hand.fingerSlots.size(); ++f)
    setJointTarget(hand.fingerSlots[f], values[f]);
}

// ---- stepping ----

void OdePhysics::step() {
  updatePlatform();
  applyControllers();
  applyExternalForces();
  for (auto& o : objects_)
    o->touchedBy = 0;
  dSpaceCollide(space_, this, &OdePhysics::nearCallback);
  dRandSetSeed(random_);  // ODE's generator is global: use this world's state
  if (options_.exactSolver)
    dWorldStep(world_, options_.stepSize);
  else
    dWorldQuickStep(world_, options_.stepSize);
  random_ = dRandGetSeed();
  dJointGroupEmpty(contacts_);
  ++steps_;
  time_ = double(steps_) * options_.stepSize;  // no drift from summing
  readJoints();
  readSensors();
  updateHands();
}

void OdePhysics::setExternalForce(const std::string& name, const Eigen::Vector3f& force) {
  if (force.isZero())
    externalForces_.erase(name);
  else
    externalForces_[name] = force.cast<double>();
}

// ODE clears a body's accumulated forces after every step: a held push is added again each step.
// Names are resolved here, so a removed object simply stops being pushed.
void OdePhysics::applyExternalForces() {
  for (const auto& [name, force] : externalForces_) {
    dBodyID body = nullptr;
    if (const auto link = model_ ? model_->linkIndex(name) : std::nullopt)
      body = bodies_[std::size_t(linkBody_[std::size_t(*link)])];
    else
      for (const auto& o : objects_)
        if (o->name == name) body = o->body;
    if (!body || dBodyIsKinematic(body)) continue;
    dBodyEnable(body);  // a disabled body ignores forces
    dBodyAddForce(body, force.x(), force.y(), force.z());
  }
}

void OdePhysics::nearCallback(void* data, dGeomID a, dGeomID b) {
  static_cast<OdePhysics*>(data)->collide(a, b);
}

void OdePhysics::collide(dGeomID a, dGeomID b) {
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  const bool dynamicA = ba && !dBodyIsKinematic(ba), dynamicB = bb && !dBodyIsKinematic(bb);
  if (!dynamicA && !dynamicB) return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
  // A held object moves with the hand: it does not collide with the robot.
  Object* object = nullptr;
  int link = -1;
  if (ta->kind == GeomTag::Kind::Object && tb->kind == GeomTag::Kind::RobotLink) {
    object = ta->object;
    link = tb->link;
  } else if (tb->kind == GeomTag::Kind::Object && ta->kind == GeomTag::Kind::RobotLink) {
    object = tb->object;
    link = ta->link;
  }
  if (object && object->heldBy >= 0) return;

  dContact contact[kMaxContacts];
  const int n = dCollide(a, b, kMaxContacts, &contact[0].geom, sizeof(dContact));
  if (n <= 0) return;
  if (object) object->touchedBy |= fingerHands_[std::size_t(link)];
  // ODE wakes a resting body touched by an enabled one, but not by a kinematic one (the base).
  if (ba && bb && dBodyIsEnabled(ba) != dBodyIsEnabled(bb)) {
    dBodyEnable(ba);
    dBodyEnable(bb);
  }
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& surface = contact[i].surface;
    surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    surface.mu = options_.friction;
    surface.soft_erp = 0.2;
    surface.soft_cfm = 1e-5;
    dJointID joint = dJointCreateContact(world_, contacts_, &contact[i]);
    dJointAttach(joint, ba, bb);
  }
}

void OdePhysics::updatePlatform() {
  if (!model_ || model_->platform().type != Platform::Type::Holonomic) return;
  dBodyID base = bodies_[0];
  const Eigen::Isometry3d pose = bodyPose(0);
  const double yaw = yawOf(pose.linear());
  const Platform& limits = model_->platform();
  const double maxLinear = limits.maxLinearVelocity * kMetrePerMm,
               maxAngular = limits.maxAngularVelocity;
  Eigen::Vector2d vWorld = Eigen::Vector2d::Zero();
  double omega = 0;
  const Eigen::Rotation2Dd toWorld(yaw);
  if (platformMode_ == PlatformMode::Velocity) {
    Eigen::Vector2d v = platformCommand_.head<2>();
    if (v.norm() > maxLinear) v *= maxLinear / v.norm();
    vWorld = toWorld * v;
    omega = std::clamp(platformCommand_.z(), -maxAngular, maxAngular);
  } else if (platformMode_ == PlatformMode::Target) {
    const Eigen::Vector2d error = platformTarget_.head<2>() - pose.translation().head<2>();
    const double yawError = wrapAngle(platformTarget_.z() - yaw);
    if (error.norm() < 0.001 && std::abs(yawError) < 0.001) {
      platformMode_ = PlatformMode::Idle;
    } else {
      vWorld = options_.platformGain * error;
      if (vWorld.norm() > maxLinear) vWorld *= maxLinear / vWorld.norm();
      omega = std::clamp(options_.platformGain * yawError, -maxAngular, maxAngular);
    }
  }
  platformVelocity_ << toWorld.inverse() * vWorld, omega;
  dBodySetLinearVel(base, vWorld.x(), vWorld.y(), 0);
  dBodySetAngularVel(base, 0, 0, omega);
}

void OdePhysics::applyControllers() {
  const double gain = options_.positionGain;
  for (JointSlot& j : joints_) {
    double v = 0, fmax = j.maxEffort;
    switch (j.mode) {
      case JointMode::Position: {
        const double target = j.limited ? std::clamp(j.target, j.lower, j.upper) : j.target;
        v = gain * (target - j.q);
        break;
      }
      case JointMode::Velocity:
        v = j.velocity;
        if (j.limited) v = std::clamp(v, gain * (j.lower - j.q), gain * (j.upper - j.q));
        break;
      case JointMode::Torque:
        fmax = 0;
        break;
    }
    v = std::clamp(v, -j.maxVelocity, j.maxVelocity);
    // On an ODE stop, the stop's one row also carries the motor, and a motor that drives away
    // from it gets its full force as a push (ODE's fudge factor), even for the tiny velocity that
    // only undoes the stop's penetration: it kicked the iCub's fingers (20 N on 30 g) off their
    // stops every few steps, and the wrist sensor read the kicks. While the set-point does not
    // ask to leave the stop, the stop holds the joint and the motor rests.
    if (j.mode != JointMode::Torque && j.odeStops && restsOnStop(j)) v = fmax = 0;
    const double torque =
        j.mode == JointMode::Torque ? std::clamp(j.torque, -j.maxEffort, j.maxEffort) : 0.0;
    if (j.prismatic) {
      dJointSetSliderParam(j.joint, dParamVel, v);
      dJointSetSliderParam(j.joint, dParamFMax, fmax);
      if (torque != 0) dJointAddSliderForce(j.joint, torque);
    } else {
      dJointSetHingeParam(j.joint, dParamVel, v);
      dJointSetHingeParam(j.joint, dParamFMax, fmax);
      if (torque != 0) dJointAddHingeTorque(j.joint, torque);
    }
  }
}

bool OdePhysics::restsOnStop(const JointSlot& j) {
  const bool position = j.mode == JointMode::Position;
  if (j.q <= j.lower) return position ? j.target <= j.lower : j.velocity <= 0;
  if (j.q >= j.upper) return position ? j.target >= j.upper : j.velocity >= 0;
  return false;
}

void OdePhysics::readJoints() {
  for (JointSlot& j : joints_) {
    const dJointFeedback& fb = j.feedback;
    const Eigen::Vector3d f1 = vec(fb.f1), t1 = vec(fb.t1);
    const Eigen::Vector3d p1 = vec(dBodyGetPosition(dJointGetBody(j.joint, 0)));
    const double applied =
        j.mode == JointMode::Torque ? std::clamp(j.torque, -j.maxEffort, j.maxEffort) : 0.0;
    dVector3 axis;
    if (j.prismatic) {
      j.q = dJointGetSliderPosition(j.joint);
      j.qd = dJointGetSliderPositionRate(j.joint);
      dJointGetSliderAxis(j.joint, axis);
      j.tau = vec(axis).dot(f1) + applied;
    } else {
      const double raw = dJointGetHingeAngle(j.joint);
      j.q += wrapAngle(raw - j.lastRaw);  // unwrapped: continuous joints turn past +-pi
      j.lastRaw = raw;
      j.qd = dJointGetHingeAngleRate(j.joint);
      dVector3 anchor;
      dJointGetHingeAnchor(j.joint, anchor);
      dJointGetHingeAxis(j.joint, axis);
      // The joint's torque on the child about the axis, through the anchor.
      j.tau = vec(axis).dot(t1 + (p1 - vec(anchor)).cross(f1)) + applied;
    }
  }
}

void OdePhysics::updateHands() {
  for (std::size_t h = 0; h < hands_.size(); ++h) {
    HandSlot& hand = hands_[h];
    if (hand.command == HandState::Command::Open) continue;
    if (hand.held) continue;
    if (!hand.closed && time_ - hand.commandTime >= options_.handSettleTime) {
      hand.closed = std::all_of(hand.fingerSlots.begin(), hand.fingerSlots.end(), [&](int s) {
        const JointSlot& j = joints_[std::size_t(s)];
        const double reach = j.prismatic ? 0.0005 : 0.02, stall = j.prismatic ? 0.005 : 0.05;
        return std::abs(j.q - std::clamp(j.target, j.lower, j.upper)) < reach ||
               std::abs(j.qd) < stall;
      });
    }
    if (!hand.closed) continue;
    const Eigen::Vector3d grasp = linkPose(hand.hand->graspLink).translation();
    const double radius = hand.hand->graspRadius * kMetrePerMm;
    Object* best = nullptr;
    double bestDistance = 0;
    for (auto& o : objects_) {
      if (o->isStatic || o->heldBy >= 0) continue;
      const double distance = (vec(dBodyGetPosition(o->body)) - grasp).norm();
      const bool touching = (o->touchedBy >> h) & 1u;
      if ((touching || distance <= radius) && (!best || distance < bestDistance)) {
        best = o.get();
        bestDistance = distance;
      }
    }
    if (best) attach(hand, *best);
  }
}

void OdePhysics::attach(HandSlot& hand, Object& object) {
  hand.attachment = dJointCreateFixed(world_, nullptr);
  dJointAttach(hand.attachment, object.body, bodies_[std::size_t(hand.graspBody)]);
  dJointSetFixed(hand.attachment);
  hand.held = &object;
  object.heldBy = int(&hand - hands_.data());
  dBodyEnable(object.body);
  dBodySetAutoDisableFlag(object.body, 0);  // it moves with the hand, never rests on its own
  // The fingers stay where the object stopped them (they would close through it otherwise).
  for (int s : hand.fingerSlots)
    joints_[std::size_t(s)].target = joints_[std::size_t(s)].q;
}

void OdePhysics::release(HandSlot& hand) {
  if (!hand.held) return;
  dJointDestroy(hand.attachment);
  hand.attachment = nullptr;
  dBodySetAutoDisableFlag(hand.held->body, 1);
  dBodyEnable(hand.held->body);
  hand.held->heldBy = -1;
  hand.held = nullptr;
}

// ---- state ----

void OdePhysics::readSensors() {
  for (SensorSlot& sensor : sensors_) {
    const Eigen::Isometry3d frame = linkPose(sensor.frameLink) * sensor.frameOffset;
    const Eigen::Vector3d f1 = vec(sensor.feedback.f1), t1 = vec(sensor.feedback.t1);
    const Eigen::Vector3d p1 = vec(dBodyGetPosition(dJointGetBody(sensor.joint, 0)));
    // The joint's wrench on the distal body about the frame origin; the sensor reads its opposite.
    const Eigen::Vector3d torque = t1 + (p1 - frame.translation()).cross(f1);
    const Eigen::Matrix3d toFrame = frame.linear().transpose();
    WrenchFilter::Sample sample;
    sample << toFrame * -f1, toFrame * -torque;
    sensor.filter.add(sample);
  }
}

Eigen::Isometry3d OdePhysics::bodyPose(int body) const {
  dBodyID b = bodies_[std::size_t(body)];
  return poseOf(dBodyGetPosition(b), dBodyGetRotation(b));
}

Eigen::Isometry3d OdePhysics::linkPose(int link) const {
  return bodyPose(linkBody_[std::size_t(link)]) * bodyToLink_[std::size_t(link)];
}

void OdePhysics::rebuildLayout() {
  auto layout = std::make_shared<SnapshotLayout>();
  if (model_) {
    layout->robot = model_->name();
    layout->joints = model_->movableJointNames();
    for (const Link& l : model_->links())
      layout->links.push_back(l.name);
    for (const HandSlot& h : hands_) {
      layout->hands.push_back(h.hand->name);
      layout->handShapes.push_back(h.shapeNames);
    }
    for (const auto& [name, sensor] : model_->forceTorqueSensors())
      layout->forceTorqueSensors.push_back(name);
  }
  for (const auto& o : objects_) {
    layout->objects.push_back(o->name);
    layout->objectIsStatic.push_back(o->isStatic);
  }
  layout->buildIndex();
  layout_ = std::move(layout);
  layoutDirty_ = false;
}

void OdePhysics::fillSnapshot(Snapshot& out) {
  if (layoutDirty_) rebuildLayout();
  out.layout = layout_;
  out.time = time_;
  out.step = steps_;

  const std::size_t nj = joints_.size();
  out.jointAngles.resize(nj);
  out.jointVelocities.resize(nj);
  out.jointTorques.resize(nj);
  out.jointModes.resize(nj);
  for (std::size_t i = 0; i < nj; ++i) {
    const JointSlot& j = joints_[i];
    out.jointAngles[i] = float(j.q / j.toOde);
    out.jointVelocities[i] = float(j.qd / j.toOde);
    out.jointTorques[i] = float(j.tau);
    out.jointModes[i] = j.mode;
  }

  bodyPoses_.resize(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    bodyPoses_[b] = bodyPose(int(b));
  out.linkPoses.resize(linkBody_.size());
  for (std::size_t l = 0; l < linkBody_.size(); ++l)
    out.linkPoses[l] = toApi(bodyPoses_[std::size_t(linkBody_[l])] * bodyToLink_[l]);

  if (model_) {
    const Eigen::Isometry3d root = bodyPoses_[0] * bodyToLink_[std::size_t(model_->rootLink())];
    out.platform = {float(root.translation().x() / kMetrePerMm),
                    float(root.translation().y() / kMetrePerMm), float(yawOf(root.linear()))};
  }
  out.platformVelocity =
      Eigen::Vector3f(float(platformVelocity_.x() / kMetrePerMm),
                      float(platformVelocity_.y() / kMetrePerMm), float(platformVelocity_.z()));
  out.platformMoving = platformVelocity_.squaredNorm() > 0;

  out.objectPoses.resize(objects_.size());
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const Object& o = *objects_[i];
    out.objectPoses[i] = o.body ? toApi(poseOf(dBodyGetPosition(o.body), dBodyGetRotation(o.body)))
                                : toApi(poseOf(dGeomGetPosition(o.geom), dGeomGetRotation(o.geom)));
  }

  out.hands.resize(hands_.size());
  for (std::size_t h = 0; h < hands_.size(); ++h) {
    const HandSlot& hand = hands_[h];
    HandState& state = out.hands[h];
    state.command = hand.command;
    state.shape = hand.shape;
    state.closed = hand.closed || hand.held;
    state.attachedObject = -1;
    for (std::size_t i = 0; hand.held && i < objects_.size(); ++i)
      if (objects_[i].get() == hand.held) state.attachedObject = int(i);
  }

  out.forceTorque.resize(sensors_.size());
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    const WrenchFilter::Sample w = sensors_[s].filter.reading();
    out.forceTorque[s].force = w.head<3>().cast<float>();
    out.forceTorque[s].torque = w.tail<3>().cast<float>();
  }
}

}  // namespace scc::sim
