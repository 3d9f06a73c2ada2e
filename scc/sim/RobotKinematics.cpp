// Forward kinematics and Jacobians of a RobotModel (declared in RobotModel.h): pure functions of
// the model and the joint values, so any thread may call them.
#include <stdexcept>

#include "scc/sim/RobotModel.h"

namespace scc::sim {

namespace {

// The child frame of a joint relative to its parent link for the joint value q.
Eigen::Isometry3f jointTransform(const Joint& joint, float q) {
  switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous:
      return joint.origin * Eigen::AngleAxisf(q, joint.axis);
    case JointType::Prismatic:
      return joint.origin * Eigen::Translation3f(joint.axis * q);
    case JointType::Fixed:
      return joint.origin;
  }
  return joint.origin;
}

float valueAt(std::span<const float> q, int joint) {
  return std::size_t(joint) < q.size() ? q[std::size_t(joint)] : 0.0f;
}

}  // namespace

std::vector<std::string> RobotModel::frames() const {
  std::vector<std::string> names;
  names.reserve(links_.size() + tcps_.size());
  for (const Link& l : links_)
    names.push_back(l.name);
  for (const auto& [name, tcp] : tcps_)
    names.push_back(name);
  return names;
}

bool RobotModel::hasFrame(const std::string& frame) const {
  return resolveFrame(frame).has_value();
}

std::vector<float> RobotModel::jointVector(const JointValues& q) const {
  std::vector<float> values(joints_.size(), 0.0f);
  for (const auto& [name, value] : q) {
    const auto it = jointIndex_.find(name);
    if (it != jointIndex_.end()) values[std::size_t(it->second)] = value;
  }
  return values;
}

std::vector<Eigen::Isometry3f> RobotModel::linkPoses(std::span<const float> q,
                                                     const Eigen::Isometry3f& basePose) const {
  std::vector<Eigen::Isometry3f> poses(links_.size(), Eigen::Isometry3f::Identity());
  if (links_.empty()) return poses;
  poses[std::size_t(root_)] = basePose;
  // Joints are numbered depth first, so a joint's parent link is placed before the joint is
  // visited.
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const Joint& joint = joints_[j];
    poses[std::size_t(joint.childLink)] =
        poses[std::size_t(joint.parentLink)] * jointTransform(joint, valueAt(q, int(j)));
  }
  return poses;
}

Eigen::Matrix4f RobotModel::framePose(const std::string& frame, const JointValues& q,
                                      const Eigen::Matrix4f& basePose) const {
  const std::vector<float> values = jointVector(q);
  return framePose(frame, std::span<const float>(values), basePose);
}

Eigen::Matrix4f RobotModel::framePose(const std::string& frame, std::span<const float> q,
                                      const Eigen::Matrix4f& basePose) const {
  const auto resolved = resolveFrame(frame);
  if (!resolved) throw std::out_of_range("robot '" + name_ + "' has no frame '" + frame + "'");
  // Only the path from the root to the frame's link matters: multiply from the link upwards.
  Eigen::Isometry3f pose = resolved->second;
  for (int l = resolved->first; links_[std::size_t(l)].parentJoint >= 0;) {
    const int j = links_[std::size_t(l)].parentJoint;
    pose = jointTransform(joints_[std::size_t(j)], valueAt(q, j)) * pose;
    l = joints_[std::size_t(j)].parentLink;
  }
  return (Eigen::Isometry3f(basePose) * pose).matrix();
}

Eigen::Matrix<float, 6, Eigen::Dynamic> RobotModel::jacobian(const std::string& chain,
                                                             const JointValues& q,
                                                             const Eigen::Matrix4f& basePose,
                                                             const std::string& frame) const {
  const std::vector<float> values = jointVector(q);
  return jacobian(chain, std::span<const float>(values), basePose, frame);
}

Eigen::Matrix<float, 6, Eigen::Dynamic> RobotModel::jacobian(const std::string& chainName,
                                                             std::span<const float> q,
                                                             const Eigen::Matrix4f& basePose,
                                                             const std::string& frame) const {
  const auto chainIt = chains_.find(chainName);
  if (chainIt == chains_.end())
    throw std::out_of_range("robot '" + name_ + "' has no kinematic chain '" + chainName + "'");
  const Chain& chain = chainIt->second;
  const std::string frameName = !frame.empty()       ? frame
                                : !chain.tcp.empty() ? chain.tcp
                                                     : links_[std::size_t(chain.tipLink)].name;
  const auto resolved = resolveFrame(frameName);
  if (!resolved) throw std::out_of_range("robot '" + name_ + "' has no frame '" + frameName + "'");

  const std::vector<Eigen::Isometry3f> poses = linkPoses(q, Eigen::Isometry3f(basePose));
  const Eigen::Vector3f point =
      (poses[std::size_t(resolved->first)] * resolved->second).translation();
  Eigen::Matrix<float, 6, Eigen::Dynamic> J =
      Eigen::Matrix<float, 6, Eigen::Dynamic>::Zero(6, Eigen::Index(chain.joints.size()));
  for (std::size_t c = 0; c < chain.joints.size(); ++c) {
    const Joint& joint = joints_[std::size_t(chain.joints[c])];
    if (!isAncestor(joint.childLink, resolved->first))
      continue;  // this joint does not move the frame
    // The child frame's origin lies on the axis, and the axis is constant in the child frame.
    const Eigen::Isometry3f& child = poses[std::size_t(joint.childLink)];
    const Eigen::Vector3f axis = child.linear() * joint.axis;
    if (joint.type == JointType::Prismatic) {
      J.block<3, 1>(0, Eigen::Index(c)) = axis;
    } else {
      J.block<3, 1>(0, Eigen::Index(c)) = axis.cross(point - child.translation());
      J.block<3, 1>(3, Eigen::Index(c)) = axis;
    }
  }
  return J;
}

std::vector<std::string> RobotModel::chainJointNames(const std::string& chain) const {
  const auto it = chains_.find(chain);
  if (it == chains_.end())
    throw std::out_of_range("robot '" + name_ + "' has no kinematic chain '" + chain + "'");
  std::vector<std::string> names;
  for (int j : it->second.joints)
    names.push_back(joints_[std::size_t(j)].name);
  return names;
}

}  // namespace scc::sim
