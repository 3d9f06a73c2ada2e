#include "scc/sim/RobotModel.h"

#include "scc/sim/UrdfLines.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace scc::sim {

namespace {

constexpr float kMetre = 1000.0f;  // mm per m

// A failure while reading; caught at the API boundary and returned as an Error.
struct ReadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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

std::optional<std::string> readText(const std::filesystem::path& path, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    error = "no such file";
    return std::nullopt;
  }
  if (std::filesystem::is_directory(path, ec)) {
    error = "is a directory";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot be read";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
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

// Builds a RobotModel from a parsed URDF and the side file's JSON. Throws ReadError with a message
// that names the file and the place in it; the public functions turn that into an Error.
class RobotModelReader {
 public:
  RobotModelReader(std::string urdfName, std::string sideName)
      : urdfName_(std::move(urdfName)), sideName_(std::move(sideName)) {}

  RobotModel read(const std::string& urdfXml, const std::string& sideJson) {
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
    nlohmann::json side;
    try {
      side = nlohmann::json::parse(sideJson);
    } catch (const nlohmann::json::exception& e) {
      throw ReadError(sideName_ + ": " + e.what());
    }
    readSide(side);
    return std::move(model_);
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
  [[noreturn]] void sideError(const std::string& where, const std::string& what) const {
    throw ReadError(sideName_ + ": " + where + ": " + what);
  }

  // ---- URDF ----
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

  // ---- side file ----
  int link(const nlohmann::json& value, const std::string& where) const {
    if (!value.is_string()) sideError(where, "expected a link name (string)");
    const auto it = model_.linkIndex_.find(value.get<std::string>());
    if (it == model_.linkIndex_.end())
      sideError(where, "no link '" + value.get<std::string>() + "' in " + urdfName_);
    return it->second;
  }
  int joint(const nlohmann::json& value, const std::string& where) const {
    if (!value.is_string()) sideError(where, "expected a joint name (string)");
    const auto it = model_.jointIndex_.find(value.get<std::string>());
    if (it == model_.jointIndex_.end())
      sideError(where, "no joint '" + value.get<std::string>() + "' in " + urdfName_);
    return it->second;
  }
  int movableJoint(const nlohmann::json& value, const std::string& where) const {
    const int j = joint(value, where);
    if (!model_.joints_[std::size_t(j)].movable())
      sideError(where, "joint '" + value.get<std::string>() + "' is fixed");
    return j;
  }
  float number(const nlohmann::json& object, const char* key, const std::string& where,
               std::optional<float> fallback) const {
    if (!object.contains(key)) {
      if (!fallback) sideError(where, std::string("missing \"") + key + "\"");
      return *fallback;
    }
    const auto& value = object.at(key);
    if (!value.is_number()) sideError(where + "." + key, "expected a number");
    const float result = value.get<float>();
    if (!std::isfinite(result)) sideError(where + "." + key, "expected a finite number");
    return result;
  }
  const nlohmann::json& object(const nlohmann::json& parent, const char* key,
                               const std::string& where) const {
    if (!parent.contains(key)) sideError(where, std::string("missing \"") + key + "\"");
    const auto& value = parent.at(key);
    if (!value.is_object()) sideError(where + "." + key, "expected an object");
    return value;
  }
  Eigen::Vector3f vector3(const nlohmann::json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != 3 ||
        !std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_number(); }))
      sideError(where, "expected an array of 3 numbers");
    return {value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
  }
  void checkKeys(const nlohmann::json& object, std::initializer_list<const char*> keys,
                 const std::string& where) const {
    for (const auto& [key, value] : object.items()) {
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
        sideError(where, "unknown key \"" + key + "\"");
    }
  }

  void readSide(const nlohmann::json& side) {
    if (!side.is_object()) sideError("top level", "expected an object");
    checkKeys(side,
              {"name", "comment", "conventions", "urdf", "platform", "chains", "tcps", "hands",
               "ftSensors", "head"},
              "top level");
    if (!side.contains("name") || !side["name"].is_string() ||
        side["name"].get<std::string>().empty())
      sideError("name", "expected the robot's name (a non-empty string)");
    model_.name_ = side["name"].get<std::string>();
    readPlatform(side);
    if (side.contains("tcps")) readTcps(side["tcps"]);  // before chains, which name TCPs
    if (side.contains("chains")) readChains(side["chains"]);
    if (side.contains("hands")) readHands(side["hands"]);
    if (side.contains("ftSensors")) readFtSensors(side["ftSensors"]);
    if (side.contains("head")) readHead(side["head"]);
  }

  void readPlatform(const nlohmann::json& side) {
    model_.platform_.baseLink = model_.root_;
    if (!side.contains("platform")) return;
    const auto& p = side["platform"];
    if (!p.is_object()) sideError("platform", "expected an object");
    checkKeys(p, {"type", "baseLink", "maxLinearVelocity", "maxAngularVelocity"}, "platform");
    const std::string type = p.value("type", std::string("fixed"));
    if (type == "holonomic")
      model_.platform_.type = Platform::Type::Holonomic;
    else if (type == "fixed")
      model_.platform_.type = Platform::Type::Fixed;
    else
      sideError("platform.type", "expected \"holonomic\" or \"fixed\", not \"" + type + "\"");
    if (p.contains("baseLink") && link(p["baseLink"], "platform.baseLink") != model_.root_)
      sideError("platform.baseLink",
                "must be the URDF's root link '" + model_.links_[0].name + "'");
    model_.platform_.maxLinearVelocity = number(p, "maxLinearVelocity", "platform", 500.0f);
    model_.platform_.maxAngularVelocity = number(p, "maxAngularVelocity", "platform", 1.0f);
    if (model_.platform_.maxLinearVelocity <= 0 || model_.platform_.maxAngularVelocity <= 0)
      sideError("platform", "velocity limits must be positive");
  }

  void readTcps(const nlohmann::json& tcps) {
    if (!tcps.is_object()) sideError("tcps", "expected an object");
    for (const auto& [name, value] : tcps.items()) {
      const std::string where = "tcps." + name;
      if (!value.is_object()) sideError(where, "expected an object");
      checkKeys(value, {"link", "offset"}, where);
      if (model_.linkIndex_.count(name)) sideError(where, "a link has this name already");
      TcpFrame tcp;
      tcp.name = name;
      if (!value.contains("link")) sideError(where, "missing \"link\"");
      tcp.link = link(value["link"], where + ".link");
      if (value.contains("offset")) {
        const auto& offset = value["offset"];
        if (!offset.is_object())
          sideError(where + ".offset", "expected an object with xyz and rpy");
        checkKeys(offset, {"xyz", "rpy"}, where + ".offset");
        const Eigen::Vector3f xyz = offset.contains("xyz")
                                        ? vector3(offset["xyz"], where + ".offset.xyz")
                                        : Eigen::Vector3f::Zero();
        const Eigen::Vector3f rpy = offset.contains("rpy")
                                        ? vector3(offset["rpy"], where + ".offset.rpy")
                                        : Eigen::Vector3f::Zero();
        tcp.offset = poseFromXyzRpy(xyz, rpy);
      }
      model_.tcps_[name] = tcp;
    }
  }

  void readChains(const nlohmann::json& chains) {
    if (!chains.is_object()) sideError("chains", "expected an object");
    for (const auto& [name, value] : chains.items()) {
      const std::string where = "chains." + name;
      if (!value.is_object()) sideError(where, "expected an object");
      checkKeys(value, {"base", "tip", "tcp"}, where);
      Chain chain;
      chain.name = name;
      if (!value.contains("base") || !value.contains("tip"))
        sideError(where, "needs \"base\" and \"tip\" links");
      chain.baseLink = link(value["base"], where + ".base");
      chain.tipLink = link(value["tip"], where + ".tip");
      if (!model_.isAncestor(chain.baseLink, chain.tipLink))
        sideError(where, "tip link '" + model_.links_[std::size_t(chain.tipLink)].name +
                             "' is not below base link '" +
                             model_.links_[std::size_t(chain.baseLink)].name + "'");
      for (int l = chain.tipLink; l != chain.baseLink;) {
        const int j = model_.links_[std::size_t(l)].parentJoint;
        if (model_.joints_[std::size_t(j)].movable()) chain.joints.push_back(j);
        l = model_.joints_[std::size_t(j)].parentLink;
      }
      std::reverse(chain.joints.begin(), chain.joints.end());
      if (chain.joints.empty()) sideError(where, "no movable joint between base and tip");
      if (value.contains("tcp")) {
        if (!value["tcp"].is_string()) sideError(where + ".tcp", "expected a frame name");
        chain.tcp = value["tcp"].get<std::string>();
        const auto frame = model_.resolveFrame(chain.tcp);
        if (!frame) sideError(where + ".tcp", "no link or TCP '" + chain.tcp + "'");
        if (!model_.isAncestor(chain.tipLink, frame->first))
          sideError(where + ".tcp", "'" + chain.tcp + "' is not on or below the tip link");
      }
      model_.chains_[name] = std::move(chain);
    }
  }

  std::vector<float> fingerValues(const Hand& hand, const nlohmann::json& values,
                                  const std::string& where,
                                  const std::vector<float>* defaults) const {
    if (!values.is_object()) sideError(where, "expected an object {joint: value}");
    std::vector<float> result =
        defaults ? *defaults : std::vector<float>(hand.fingerJoints.size(), NAN);
    for (const auto& [jointName, value] : values.items()) {
      const int j = joint(jointName, where);
      const auto it = std::find(hand.fingerJoints.begin(), hand.fingerJoints.end(), j);
      if (it == hand.fingerJoints.end())
        sideError(where + "." + jointName, "not a finger joint of this hand");
      if (!value.is_number()) sideError(where + "." + jointName, "expected a number");
      const Joint& jt = model_.joints_[std::size_t(j)];
      const float v = value.get<float>();
      if (jt.limited() && (v < jt.lower - 1e-4f || v > jt.upper + 1e-4f))
        sideError(where + "." + jointName, "outside the joint's limits");
      result[std::size_t(it - hand.fingerJoints.begin())] = v;
    }
    for (std::size_t i = 0; i < result.size(); ++i)
      if (std::isnan(result[i]))
        sideError(where, "no value for finger joint '" +
                             model_.joints_[std::size_t(hand.fingerJoints[i])].name + "'");
    return result;
  }

  void collectSubtree(int link, std::vector<int>& out) const {
    out.push_back(link);
    for (int j : model_.links_[std::size_t(link)].childJoints)
      collectSubtree(model_.joints_[std::size_t(j)].childLink, out);
  }

  void readHands(const nlohmann::json& hands) {
    if (!hands.is_object()) sideError("hands", "expected an object");
    for (const auto& [name, value] : hands.items()) {
      const std::string where = "hands." + name;
      if (!value.is_object()) sideError(where, "expected an object");
      checkKeys(value, {"fingers", "open", "closed", "shapes", "graspLink", "graspRadius"}, where);
      Hand hand;
      hand.name = name;
      if (!value.contains("fingers") || !value["fingers"].is_array() || value["fingers"].empty())
        sideError(where + ".fingers", "expected a non-empty array of joint names");
      for (std::size_t i = 0; i < value["fingers"].size(); ++i)
        hand.fingerJoints.push_back(
            movableJoint(value["fingers"][i], where + ".fingers[" + std::to_string(i) + "]"));
      hand.open = fingerValues(hand, object(value, "open", where), where + ".open", nullptr);
      hand.closed = fingerValues(hand, object(value, "closed", where), where + ".closed", nullptr);
      if (value.contains("shapes")) {
        const auto& shapes = object(value, "shapes", where);
        for (const auto& [shapeName, shape] : shapes.items()) {
          if (shapeName == "Open" || shapeName == "Closed")
            sideError(where + ".shapes." + shapeName,
                      "\"Open\" and \"Closed\" are reserved shape names");
          hand.shapes[shapeName] =
              fingerValues(hand, shape, where + ".shapes." + shapeName, &hand.open);
        }
      }
      if (!value.contains("graspLink")) sideError(where, "missing \"graspLink\"");
      hand.graspLink = link(value["graspLink"], where + ".graspLink");
      hand.graspRadius = number(value, "graspRadius", where, std::nullopt);
      if (hand.graspRadius < 0) sideError(where + ".graspRadius", "must not be negative");
      for (int j : hand.fingerJoints)
        collectSubtree(model_.joints_[std::size_t(j)].childLink, hand.fingerLinks);
      std::sort(hand.fingerLinks.begin(), hand.fingerLinks.end());
      hand.fingerLinks.erase(std::unique(hand.fingerLinks.begin(), hand.fingerLinks.end()),
                             hand.fingerLinks.end());
      model_.hands_[name] = std::move(hand);
    }
  }

  void readFtSensors(const nlohmann::json& sensors) {
    if (!sensors.is_object()) sideError("ftSensors", "expected an object");
    for (const auto& [name, value] : sensors.items()) {
      const std::string where = "ftSensors." + name;
      if (!value.is_object()) sideError(where, "expected an object");
      checkKeys(value, {"joint", "frame"}, where);
      ForceTorqueSensor sensor;
      sensor.name = name;
      if (!value.contains("joint")) sideError(where, "missing \"joint\"");
      sensor.joint = joint(value["joint"], where + ".joint");
      const Joint& j = model_.joints_[std::size_t(sensor.joint)];
      if (j.movable()) sideError(where + ".joint", "an F/T sensor joint must be a fixed joint");
      sensor.frame = model_.links_[std::size_t(j.childLink)].name;
      if (value.contains("frame")) {
        if (!value["frame"].is_string() || !model_.resolveFrame(value["frame"].get<std::string>()))
          sideError(where + ".frame", "expected a link or TCP name");
        sensor.frame = value["frame"].get<std::string>();
      }
      model_.ftSensors_[name] = sensor;
    }
  }

  void readHead(const nlohmann::json& value) {
    if (!value.is_object()) sideError("head", "expected an object");
    checkKeys(value, {"pan", "tilt", "camera"}, "head");
    Head head;
    if (!value.contains("pan") || !value.contains("tilt") || !value.contains("camera"))
      sideError("head", "needs \"pan\", \"tilt\" and \"camera\"");
    head.pan = movableJoint(value["pan"], "head.pan");
    head.tilt = movableJoint(value["tilt"], "head.tilt");
    if (!value["camera"].is_string() || !model_.resolveFrame(value["camera"].get<std::string>()))
      sideError("head.camera", "expected a link or TCP name");
    head.camera = value["camera"].get<std::string>();
    model_.head_ = head;
  }

  std::string urdfName_, sideName_;
  std::optional<UrdfLines> lines_;
  RobotModel model_;
};

Expected<RobotModel> RobotModel::fromStrings(const std::string& urdfXml,
                                             const std::string& sideJson,
                                             const std::string& urdfName,
                                             const std::string& sideName) {
  try {
    return RobotModelReader(urdfName, sideName).read(urdfXml, sideJson);
  } catch (const ReadError& e) {
    return Error{e.what()};
  } catch (const std::exception& e) {  // e.g. nlohmann type errors we did not foresee
    return Error{urdfName + " / " + sideName + ": " + e.what()};
  }
}

Expected<RobotModel> RobotModel::load(const std::filesystem::path& urdf) {
  std::filesystem::path side = urdf;
  side.replace_extension(".robot.json");
  return load(urdf, side);
}

Expected<RobotModel> RobotModel::load(const std::filesystem::path& urdf,
                                      const std::filesystem::path& sideFile) {
  std::string error;
  const auto urdfText = readText(urdf, error);
  if (!urdfText) return Error{urdf.string() + ": " + error};
  const auto sideText = readText(sideFile, error);
  if (!sideText) return Error{sideFile.string() + ": " + error + " (the robot's side file)"};
  return fromStrings(*urdfText, *sideText, urdf.string(), sideFile.string());
}

std::vector<std::string> RobotModel::movableJointNames() const {
  std::vector<std::string> names;
  for (int j : movable_)
    names.push_back(joints_[std::size_t(j)].name);
  return names;
}

std::optional<int> RobotModel::linkIndex(const std::string& name) const {
  const auto it = linkIndex_.find(name);
  return it == linkIndex_.end() ? std::nullopt : std::optional<int>(it->second);
}

std::optional<int> RobotModel::jointIndex(const std::string& name) const {
  const auto it = jointIndex_.find(name);
  return it == jointIndex_.end() ? std::nullopt : std::optional<int>(it->second);
}

bool RobotModel::isAncestor(int ancestor, int link) const {
  for (int l = link; l >= 0;) {
    if (l == ancestor) return true;
    const int j = links_[std::size_t(l)].parentJoint;
    if (j < 0) return false;
    l = joints_[std::size_t(j)].parentLink;
  }
  return false;
}

std::optional<std::pair<int, Eigen::Isometry3f>> RobotModel::resolveFrame(
    const std::string& frame) const {
  if (const auto l = linkIndex(frame))
    return std::make_pair(*l, Eigen::Isometry3f(Eigen::Isometry3f::Identity()));
  const auto it = tcps_.find(frame);
  if (it != tcps_.end()) return std::make_pair(it->second.link, it->second.offset);
  return std::nullopt;
}

Eigen::Isometry3f poseFromXyzRpy(const Eigen::Vector3f& xyz, const Eigen::Vector3f& rpy) {
  // URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z (R = Rz * Ry * Rx).
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.linear() = (Eigen::AngleAxisf(rpy.z(), Eigen::Vector3f::UnitZ()) *
                Eigen::AngleAxisf(rpy.y(), Eigen::Vector3f::UnitY()) *
                Eigen::AngleAxisf(rpy.x(), Eigen::Vector3f::UnitX()))
                   .toRotationMatrix();
  t.translation() = xyz;
  return t;
}

}  // namespace scc::sim
