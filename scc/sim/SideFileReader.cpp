// The side file of a RobotModel (RobotModelReaders.h, its format in scc-scene(5)): what the
// URDF does not say (chains, TCPs, hands, force-torque sensors, head, platform), by the names of
// the URDF's links and joints.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "scc/sim/RobotModelReaders.h"

namespace scc::sim {

class SideFileReader {
 public:
  SideFileReader(std::string sideName, std::string urdfName, RobotModel& model)
      : sideName_(std::move(sideName)), urdfName_(std::move(urdfName)), model_(model) {}

  void read(const std::string& sideJson) {
    nlohmann::json side;
    try {
      side = nlohmann::json::parse(sideJson);
    } catch (const nlohmann::json::exception& e) {
      throw ReadError(sideName_ + ": " + e.what());
    }
    readSide(side);
  }

 private:
  [[noreturn]] void sideError(const std::string& where, const std::string& what) const {
    throw ReadError(sideName_ + ": " + where + ": " + what);
  }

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

  std::string sideName_, urdfName_;
  RobotModel& model_;
};

void readSideFile(const std::string& sideJson, const std::string& sideName,
                  const std::string& urdfName, RobotModel& model) {
  SideFileReader(sideName, urdfName, model).read(sideJson);
}

}  // namespace scc::sim
