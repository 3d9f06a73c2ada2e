// The URDF part of a RobotModel (RobotModelReaders.h): urdfdom parses, this keeps the tree in
// scc's units (mm) and checks what the simulation needs (physical inertias, known shapes).
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "scc/sim/RobotModelReaders.h"
#include "scc/sim/UrdfLines.h"

namespace scc::sim {

namespace {

constexpr float kMetre = 1000.0f;  // mm per m

// urdfdom reports what is wrong through console_bridge (to stderr by default). While parsing we
// install a handler that keeps the messages, so the error can say why. console_bridge's handler
// is process-wide, hence the lock around a parse.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml,
                                        std::vector<std::string>& messages) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {  // urdfdom throws on some malformed numbers
    handler.messages.emplace_back(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  messages = std::move(handler.messages);
  return model;
}

Eigen::Isometry3f toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  t.linear() = q.normalized().toRotationMatrix().cast<float>();
  t.translation() =
      Eigen::Vector3f(float(pose.position.x), float(pose.position.y), float(pose.position.z)) *
      kMetre;
  return t;
}

bool inertiaIsPhysical(const Eigen::Matrix3f& inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver(inertia);
  const Eigen::Vector3f ev = solver.eigenvalues();
  if (ev.minCoeff() <= 0) return false;
  // Principal moments of a real body obey the triangle inequality (with a little slack for
  // rounding).
  const float slack = 1e-6f * ev.maxCoeff();
  return ev[0] + ev[1] + slack >= ev[2] && ev[0] + ev[2] + slack >= ev[1] &&
         ev[1] + ev[2] + slack >= ev[0];
}

}  // namespace

class UrdfTreeReader {
 public:
  UrdfTreeReader(std::string urdfName, RobotModel& model)
      : urdfName_(std::move(urdfName)), model_(model) {}

  void read(const std::string& urdfXml) {
    lines_.emplace(urdfXml);
    if (const auto& syntax = lines_->syntaxError())
      throw ReadError(urdfName_ + ":" + std::to_string(syntax->first) + ": " + syntax->second);
    std::vector<std::string> messages;
    const auto urdf = parseUrdf(urdfXml, messages);
    if (!urdf) {
      std::string why = messages.empty() ? "not a valid URDF document" : messages.front();
      for (std::size_t i = 1; i < messages.size() && i < 3; ++i)
        why += "; " + messages[i];
      throw ReadError(urdfName_ + ": " + why);
    }
    readTree(*urdf);
  }

 private:
  [[noreturn]] void urdfError(const std::string& what) const {
    throw ReadError(urdfName_ + ": " + what);
  }
  // "file:line: link 'x': what", the line found by UrdfLines (without it when not found).
  [[noreturn]] void urdfErrorAt(const std::string& element, const std::string& name,
                                const std::string& what) const {
    const auto line = lines_ ? lines_->line(element, name) : std::nullopt;
    throw ReadError(urdfName_ + (line ? ":" + std::to_string(*line) : "") + ": " + element + " '" +
                    name + "': " + what);
  }

  void readTree(const urdf::ModelInterface& urdf) {
    const auto root = urdf.getRoot();
    if (!root) urdfError("no root link");
    model_.name_ = urdf.getName();
    addLink(*root, -1);
    model_.root_ = 0;
    for (std::size_t j = 0; j < model_.joints_.size(); ++j)
      if (model_.joints_[j].movable()) model_.movable_.push_back(int(j));
  }

  // Depth first, siblings by joint name, so a parent always has a smaller index than its child
  // (forward kinematics runs in index order) and the order does not depend on the file's order.
  void addLink(const urdf::Link& in, int parentJoint) {
    const int index = int(model_.links_.size());
    Link link;
    link.name = in.name;
    link.parentJoint = parentJoint;
    if (in.inertial && in.inertial->mass > 0) {
      const auto& i = *in.inertial;
      const Eigen::Isometry3f origin = toIsometry(i.origin);
      Eigen::Matrix3f tensor;
      tensor << float(i.ixx), float(i.ixy), float(i.ixz), float(i.ixy), float(i.iyy), float(i.iyz),
          float(i.ixz), float(i.iyz), float(i.izz);
      if (!inertiaIsPhysical(tensor))
        urdfErrorAt("link", in.name,
                    "the inertia tensor is not physical (it must be positive definite and its "
                    "principal moments must satisfy the triangle inequality)");
      link.mass = float(i.mass);
      link.centerOfMass = origin.translation();
      link.inertia = origin.linear() * tensor * origin.linear().transpose();
    } else if (in.inertial && in.inertial->mass < 0) {
      urdfErrorAt("link", in.name, "negative mass");
    }
    for (const auto& collision : in.collision_array) {
      if (!collision || !collision->geometry) continue;
      Shape shape;
      shape.origin = toIsometry(collision->origin);
      switch (collision->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
          shape.kind = Shape::Kind::Box;
          shape.size =
              Eigen::Vector3f(float(box.dim.x), float(box.dim.y), float(box.dim.z)) * kMetre;
          if (shape.size.minCoeff() <= 0)
            urdfErrorAt("link", in.name, "a collision box needs positive sizes");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision->geometry);
          shape.kind = Shape::Kind::Cylinder;
          shape.radius = float(cylinder.radius) * kMetre;
          shape.length = float(cylinder.length) * kMetre;
          if (shape.radius <= 0 || shape.length <= 0)
            urdfErrorAt("link", in.name, "a collision cylinder needs a positive radius and length");
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sphere = static_cast<const urdf::Sphere&>(*collision->geometry);
          shape.kind = Shape::Kind::Sphere;
          shape.radius = float(sphere.radius) * kMetre;
          if (shape.radius <= 0)
            urdfErrorAt("link", in.name, "a collision sphere needs a positive radius");
          break;
        }
        case urdf::Geometry::MESH:
          model_.warnings_.push_back(
              urdfName_ + ": link '" + in.name +
              "': mesh collision geometry is ignored (use boxes, cylinders, spheres)");
          continue;
      }
      link.collisions.push_back(shape);
    }
    model_.linkIndex_[link.name] = index;
    model_.links_.push_back(std::move(link));

    std::vector<urdf::JointSharedPtr> children = in.child_joints;
    std::sort(children.begin(), children.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& child : children) {
      const int jointIndex = addJoint(*child, index);
      const auto childLink =
          std::find_if(in.child_links.begin(), in.child_links.end(),
                       [&](const auto& l) { return l->name == child->child_link_name; });
      if (childLink == in.child_links.end())
        urdfErrorAt("joint", child->name, "child link missing");
      addLink(**childLink, jointIndex);
      model_.joints_[std::size_t(jointIndex)].childLink =
          model_.linkIndex_.at(child->child_link_name);
      model_.links_[std::size_t(index)].childJoints.push_back(jointIndex);
    }
  }

  int addJoint(const urdf::Joint& in, int parentLink) {
    Joint joint;
    joint.name = in.name;
    joint.parentLink = parentLink;
    joint.origin = toIsometry(in.parent_to_joint_origin_transform);
    const float scale = in.type == urdf::Joint::PRISMATIC ? kMetre : 1.0f;
    switch (in.type) {
      case urdf::Joint::REVOLUTE:
        joint.type = JointType::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        joint.type = JointType::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        joint.type = JointType::Prismatic;
        break;
      case urdf::Joint::FIXED:
        joint.type = JointType::Fixed;
        break;
      case urdf::Joint::FLOATING:
      case urdf::Joint::PLANAR:
        urdfErrorAt("joint", in.name,
                    "floating and planar joints are not supported (use a holonomic platform "
                    "in the side file for a mobile base)");
      default:
        urdfErrorAt("joint", in.name, "unknown joint type");
    }
    if (joint.movable()) {
      const Eigen::Vector3f axis(float(in.axis.x), float(in.axis.y), float(in.axis.z));
      if (axis.norm() < 1e-6f) urdfErrorAt("joint", in.name, "zero axis");
      joint.axis = axis.normalized();
      if (in.limits) {
        joint.lower = float(in.limits->lower) * scale;
        joint.upper = float(in.limits->upper) * scale;
        joint.maxVelocity = float(in.limits->velocity) * scale;
        joint.maxEffort = float(in.limits->effort);
        if (joint.maxVelocity < 0 || joint.maxEffort < 0)
          urdfErrorAt("joint", in.name, "negative velocity or effort limit");
      }
      if (joint.limited() && !(joint.lower <= joint.upper))
        urdfErrorAt("joint", in.name, "lower limit above upper limit");
    }
    if (in.mimic)
      model_.warnings_.push_back(urdfName_ + ": joint '" + in.name +
                                 "': <mimic> is ignored (the joint is independent)");
    const int index = int(model_.joints_.size());
    model_.jointIndex_[joint.name] = index;
    model_.joints_.push_back(std::move(joint));
    return index;
  }

  std::string urdfName_;
  RobotModel& model_;
  std::optional<UrdfLines> lines_;
};

void readUrdfTree(const std::string& urdfXml, const std::string& urdfName, RobotModel& model) {
  UrdfTreeReader(urdfName, model).read(urdfXml);
}

}  // namespace scc::sim
