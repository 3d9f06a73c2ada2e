// The controllers of OdePhysics (OdePhysics.h): the commands of the robot's units, and what
// turns them into ODE motor settings each step (joint position/velocity/torque control, the
// holonomic platform, the hands' grasp by attachment). OdePhysics.cpp keeps the world's
// bookkeeping: bodies, objects, collisions, stepping and snapshots.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scc/sim/OdeFrames.h"
#include "scc/sim/OdePhysics.h"

namespace scc::sim {

using odeframes::kMetrePerMm;
using odeframes::vec;
using odeframes::wrapAngle;
using odeframes::yawOf;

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

// ---- controllers ----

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

}  // namespace scc::sim
