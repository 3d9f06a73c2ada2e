#pragma once
// What OdePhysics' files share (OdePhysics.cpp: the world, objects, stepping, state;
// OdeControllers.cpp: the units' commands and controllers; OdeRobotBuild.cpp: building a
// robot's bodies and joints): the unit change between the API's
// millimetres and ODE's metres, poses between Eigen and ODE, and the collision categories.
// Internal to scc/sim.
#include <ode/ode.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace scc::sim::odeframes {

inline constexpr double kMetrePerMm = 0.001;
// Collision categories: the robot does not collide with itself, its kinematic base only with
// objects (a kinematic body cannot be pushed by the floor or a table, so those contacts would
// only cost time).
inline constexpr unsigned long kStatic = 1, kObject = 2, kRobot = 4, kBase = 8;
// The heading of a rotation about z, and an angle wrapped into [-pi, pi].
inline double yawOf(const Eigen::Matrix3d& r) {
  return std::atan2(r(1, 0), r(0, 0));
}
inline double wrapAngle(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}
inline Eigen::Isometry3d toSi(const Eigen::Isometry3f& pose) {
  Eigen::Isometry3d t = pose.cast<double>();
  t.translation() *= kMetrePerMm;
  return t;
}

inline Eigen::Matrix4f toApi(const Eigen::Isometry3d& pose) {
  Eigen::Isometry3d t = pose;
  t.translation() /= kMetrePerMm;
  return t.matrix().cast<float>();
}

inline void toOde(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0;
  }
}

inline Eigen::Isometry3d poseOf(const dReal* position, const dReal* rotation) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      t.linear()(i, j) = rotation[i * 4 + j];
    t.translation()[i] = position[i];
  }
  return t;
}

inline void setBodyPose(dBodyID body, const Eigen::Isometry3d& pose) {
  dMatrix3 r;
  toOde(pose.linear(), r);
  dBodySetPosition(body, pose.translation().x(), pose.translation().y(), pose.translation().z());
  dBodySetRotation(body, r);
}

inline void setGeomPose(dGeomID geom, const Eigen::Isometry3d& pose) {
  dMatrix3 r;
  toOde(pose.linear(), r);
  dGeomSetPosition(geom, pose.translation().x(), pose.translation().y(), pose.translation().z());
  dGeomSetRotation(geom, r);
}

inline Eigen::Vector3d vec(const dReal* v) {
  return {v[0], v[1], v[2]};
}

}  // namespace scc::sim::odeframes
