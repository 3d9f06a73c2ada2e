// OdePhysics::addRobot: the robot's links as ODE bodies and geoms, its joints with their stops,
// motors and feedback, the kinematic base, the hands and the force/torque sensors (World.h).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "scc/sim/OdeFrames.h"
#include "scc/sim/OdePhysics.h"

namespace scc::sim {

namespace {

using odeframes::kBase;
using odeframes::kMetrePerMm;
using odeframes::kObject;
using odeframes::kRobot;
using odeframes::kStatic;
using odeframes::setBodyPose;
using odeframes::toOde;
using odeframes::toSi;

int filterWindow(const WorldOptions& options) {
  return std::max(1, int(std::lround(options.forceTorqueFilterTime / options.stepSize)));
}

dGeomID createGeom(dSpaceID space, const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::Box:
      return dCreateBox(space, shape.size.x() * kMetrePerMm, shape.size.y() * kMetrePerMm,
                        shape.size.z() * kMetrePerMm);
    case Shape::Kind::Cylinder:
      return dCreateCylinder(space, shape.radius * kMetrePerMm, shape.length * kMetrePerMm);
    case Shape::Kind::Sphere:
      return dCreateSphere(space, shape.radius * kMetrePerMm);
  }
  return nullptr;
}

}  // namespace

void OdePhysics::addRobot(std::shared_ptr<const RobotModel> model,
                          const Eigen::Isometry3f& basePoseMm, const JointValues& initial) {
  model_ = std::move(model);
  const RobotModel& m = *model_;
  const auto& links = m.links();
  const auto& joints = m.joints();
  const Eigen::Isometry3d base = toSi(basePoseMm);

  std::vector<bool> sensorJoint(joints.size(), false);
  for (const auto& [name, sensor] : m.forceTorqueSensors())
    sensorJoint[std::size_t(sensor.joint)] = true;

  // Rigid groups: a fixed joint (not a sensor) puts its child into its parent's body.
  linkBody_.assign(links.size(), -1);
  std::vector<int> primary{m.rootLink()};
  linkBody_[std::size_t(m.rootLink())] = 0;
  for (const Joint& j : joints) {
    if (!j.movable() && !sensorJoint[std::size_t(&j - joints.data())]) {
      linkBody_[std::size_t(j.childLink)] = linkBody_[std::size_t(j.parentLink)];
    } else {
      linkBody_[std::size_t(j.childLink)] = int(primary.size());
      primary.push_back(j.childLink);
    }
  }

  std::vector<Eigen::Isometry3d> zero;  // link poses at q = 0 relative to the root, SI
  for (const auto& p :
       m.linkPoses(std::vector<float>(joints.size(), 0.0f), Eigen::Isometry3f::Identity()))
    zero.push_back(toSi(p));

  // Bodies: origin at the group's centre of mass (ODE wants it there), axes of the primary link.
  // The root body is kinematic, so its mass does not matter: its origin stays at the root link.
  bodyToLink_.assign(links.size(), Eigen::Isometry3d::Identity());
  std::vector<Eigen::Vector3d> bodyCom(primary.size(), Eigen::Vector3d::Zero());
  for (std::size_t b = 0; b < primary.size(); ++b) {
    const Eigen::Isometry3d primaryInv = zero[std::size_t(primary[b])].inverse();
    double mass = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t l = 0; l < links.size(); ++l) {
      if (linkBody_[l] != int(b) || links[l].mass <= 0) continue;
      const Eigen::Isometry3d rel = primaryInv * zero[l];
      mass += links[l].mass;
      moment += links[l].mass * (rel * (links[l].centerOfMass.cast<double>() * kMetrePerMm));
    }
    const Eigen::Vector3d com =
        (b == 0 || mass <= 0) ? Eigen::Vector3d::Zero() : Eigen::Vector3d(moment / mass);
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (std::size_t l = 0; l < links.size(); ++l) {
      if (linkBody_[l] != int(b)) continue;
      const Eigen::Isometry3d rel = primaryInv * zero[l];
      bodyToLink_[l] = Eigen::Translation3d(-com) * rel;
      if (links[l].mass <= 0) continue;
      const Eigen::Vector3d d = rel * (links[l].centerOfMass.cast<double>() * kMetrePerMm) - com;
      inertia +=
          rel.linear() * links[l].inertia.cast<double>() * rel.linear().transpose() +
          links[l].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    if (mass <= 0) {  // a massless link on a movable joint: 10 g, a 2 cm ball
      mass = 0.01;
      inertia = Eigen::Matrix3d::Identity() * 0.4 * mass * 0.02 * 0.02;
    }
    bodyCom[b] = com;
    dMass dm;
    dMassSetParameters(&dm, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2),
                       inertia(0, 1), inertia(0, 2), inertia(1, 2));
    dBodyID body = dBodyCreate(world_);
    dBodySetMass(body, &dm);
    setBodyPose(body, base * zero[std::size_t(primary[b])] * Eigen::Translation3d(com));
    bodies_.push_back(body);
  }
  dBodySetKinematic(bodies_[0]);

  // Joints, created at q = 0: ODE takes the configuration at the time the axis is set as zero.
  std::vector<int> slotOf(joints.size(), -1);
  for (std::size_t s = 0; s < m.movableJoints().size(); ++s)
    slotOf[std::size_t(m.movableJoints()[s])] = int(s);
  std::vector<float> q0 = m.jointVector(initial);
  std::vector<dJointID> sensorJoints(joints.size(), nullptr);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Joint& joint = joints[j];
    if (!joint.movable() && !sensorJoint[j]) continue;
    dBodyID child = bodies_[std::size_t(linkBody_[std::size_t(joint.childLink)])];
    dBodyID parent = bodies_[std::size_t(linkBody_[std::size_t(joint.parentLink)])];
    const Eigen::Isometry3d childPose = base * zero[std::size_t(joint.childLink)];
    const Eigen::Vector3d axis = childPose.linear() * joint.axis.cast<double>();
    dJointID id = nullptr;
    if (!joint.movable()) {
      id = dJointCreateFixed(world_, nullptr);
      dJointAttach(id, child, parent);
      dJointSetFixed(id);
      sensorJoints[j] = id;
      continue;
    }
    JointSlot& slot = joints_.emplace_back();
    slot.modelJoint = int(j);
    slot.prismatic = joint.type == JointType::Prismatic;
    slot.toOde = slot.prismatic ? kMetrePerMm : 1.0;
    slot.limited = joint.limited();
    slot.lower = joint.lower * slot.toOde;
    slot.upper = joint.upper * slot.toOde;
    slot.maxVelocity = (joint.maxVelocity > 0 ? joint.maxVelocity
                        : slot.prismatic      ? options_.defaultMaxLinearVelocity
                                              : options_.defaultMaxVelocity) *
                       slot.toOde;
    slot.maxEffort = joint.maxEffort > 0 ? joint.maxEffort : options_.defaultMaxEffort;
    if (slot.prismatic) {
      id = dJointCreateSlider(world_, nullptr);
      dJointAttach(id, child, parent);
      dJointSetSliderAxis(id, axis.x(), axis.y(), axis.z());
      dJointSetSliderParam(id, dParamLoStop, slot.lower);
      dJointSetSliderParam(id, dParamHiStop, slot.upper);
      slot.odeStops = slot.limited;
    } else {
      id = dJointCreateHinge(world_, nullptr);
      dJointAttach(id, child, parent);
      const Eigen::Vector3d anchor = childPose.translation();
      dJointSetHingeAnchor(id, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(id, axis.x(), axis.y(), axis.z());
      // ODE's hinge stops must lie within [-pi, pi]; wider limits are the controller's job.
      if (slot.limited && slot.lower >= -std::numbers::pi && slot.upper <= std::numbers::pi) {
        dJointSetHingeParam(id, dParamLoStop, slot.lower);
        dJointSetHingeParam(id, dParamHiStop, slot.upper);
        slot.odeStops = true;
      }
    }
    slot.joint = id;
    dJointSetFeedback(id, &slot.feedback);
    float& v = q0[j];
    if (slot.limited) v = std::clamp(v, joint.lower, joint.upper);
  }

  // The initial configuration: move every body to its pose at the initial angles.
  const std::vector<Eigen::Isometry3f> initialPoses = m.linkPoses(q0, basePoseMm);
  for (std::size_t b = 1; b < primary.size(); ++b)
    setBodyPose(bodies_[b],
                toSi(initialPoses[std::size_t(primary[b])]) * Eigen::Translation3d(bodyCom[b]));
  for (JointSlot& slot : joints_) {
    slot.q = slot.target = q0[std::size_t(slot.modelJoint)] * slot.toOde;
    slot.lastRaw =
        slot.prismatic ? dJointGetSliderPosition(slot.joint) : dJointGetHingeAngle(slot.joint);
  }

  // Collision geometry.
  for (std::size_t l = 0; l < links.size(); ++l) {
    const int body = linkBody_[l];
    for (const Shape& shape : links[l].collisions) {
      dGeomID geom = createGeom(space_, shape);
      GeomTag& tag = robotTags_.emplace_back();
      tag.kind = GeomTag::Kind::RobotLink;
      tag.link = int(l);
      dGeomSetData(geom, &tag);
      dGeomSetBody(geom, bodies_[std::size_t(body)]);
      const Eigen::Isometry3d offset = bodyToLink_[l] * toSi(shape.origin);
      dMatrix3 r;
      toOde(offset.linear(), r);
      dGeomSetOffsetPosition(geom, offset.translation().x(), offset.translation().y(),
                             offset.translation().z());
      dGeomSetOffsetRotation(geom, r);
      dGeomSetCategoryBits(geom, body == 0 ? kBase : kRobot);
      dGeomSetCollideBits(geom, body == 0 ? kObject : kStatic | kObject);
      robotGeoms_.push_back(geom);
    }
  }

  // Hands and sensors, in the model's (name) order.
  if (m.hands().size() > 32) throw std::logic_error("robot '" + m.name() + "': more than 32 hands");
  fingerHands_.assign(links.size(), 0);
  for (const auto& [name, hand] : m.hands()) {
    HandSlot& slot = hands_.emplace_back();
    slot.hand = &hand;
    for (int j : hand.fingerJoints)
      slot.fingerSlots.push_back(slotOf[std::size_t(j)]);
    for (const auto& [shapeName, values] : hand.shapes)
      slot.shapeNames.push_back(shapeName);
    slot.graspBody = linkBody_[std::size_t(hand.graspLink)];
    for (int l : hand.fingerLinks)
      fingerHands_[std::size_t(l)] |= 1u << (hands_.size() - 1);
  }
  for (const auto& [name, sensor] : m.forceTorqueSensors()) {
    SensorSlot& slot = sensors_.emplace_back();
    slot.joint = sensorJoints[std::size_t(sensor.joint)];
    dJointSetFeedback(slot.joint, &slot.feedback);
    const auto frame = m.resolveFrame(sensor.frame);
    slot.frameLink = frame->first;
    slot.frameOffset = toSi(frame->second);
    slot.filter = WrenchFilter(filterWindow(options_));
  }
  layoutDirty_ = true;
}

}  // namespace scc::sim
