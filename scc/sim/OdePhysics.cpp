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
using odeframes::yawOf;

constexpr int kMaxContacts = 4;  // per geom pair: enough for a box resting on a face
// A free object slower than this for kRestSteps steps in a row is at rest (auto-disable).
constexpr double kRestLinear = 0.002, kRestAngular = 0.02;  // m/s, rad/s
constexpr int kRestSteps = 50;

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
