#include "scc/sim/units/Scene.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace scc::sim {

namespace {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw SceneError(where + ": " + what);
}

void allowOnly(const nlohmann::json& object, std::initializer_list<const char*> keys,
               const std::string& where) {
  for (const auto& [key, value] : object.items()) {
    if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
      fail(where, "unknown key \"" + key + "\"");
  }
}

Eigen::Vector3f vector3(const nlohmann::json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 3 ||
      !std::all_of(v.begin(), v.end(), [](const auto& x) { return x.is_number(); }))
    fail(where, "expected an array of 3 numbers");
  return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
}

Eigen::Matrix4f pose(const nlohmann::json& v, const std::string& where) {
  if (!v.is_object()) fail(where, "expected {\"xyz\": [..], \"rpy\": [..]}");
  allowOnly(v, {"xyz", "rpy"}, where);
  const Eigen::Vector3f xyz =
      v.contains("xyz") ? vector3(v["xyz"], where + ".xyz") : Eigen::Vector3f::Zero();
  const Eigen::Vector3f rpy =
      v.contains("rpy") ? vector3(v["rpy"], where + ".rpy") : Eigen::Vector3f::Zero();
  return poseFromXyzRpy(xyz, rpy).matrix();
}

std::vector<SceneBox> readBoxes(const nlohmann::json& list, const std::string& where,
                                bool dynamic) {
  if (!list.is_array()) fail(where, "expected an array");
  std::vector<SceneBox> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const auto& b = list[i];
    if (!b.is_object()) fail(at, "expected an object");
    if (dynamic)
      allowOnly(b, {"name", "size", "mass", "pose"}, at);
    else
      allowOnly(b, {"name", "size", "pose"}, at);
    SceneBox box;
    if (!b.contains("name") || !b["name"].is_string() || b["name"].get<std::string>().empty())
      fail(at, "needs a \"name\"");
    box.name = b["name"].get<std::string>();
    if (!b.contains("size")) fail(at, "needs a \"size\" [x, y, z] in mm");
    box.size = vector3(b["size"], at + ".size");
    if (box.size.minCoeff() <= 0) fail(at + ".size", "sizes must be positive (mm)");
    if (dynamic) {
      if (!b.contains("mass") || !b["mass"].is_number() || b["mass"].get<float>() <= 0)
        fail(at, "needs a positive \"mass\" (kg)");
      box.mass = b["mass"].get<float>();
    }
    if (b.contains("pose")) box.pose = pose(b["pose"], at + ".pose");
    out.push_back(box);
  }
  return out;
}

std::vector<ScenePush> readPushes(const nlohmann::json& list, const std::string& where) {
  if (!list.is_array()) fail(where, "expected an array");
  std::vector<ScenePush> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const auto& p = list[i];
    if (!p.is_object()) fail(at, "expected an object");
    allowOnly(p, {"body", "force", "from", "until"}, at);
    ScenePush push;
    if (!p.contains("body") || !p["body"].is_string() || p["body"].get<std::string>().empty())
      fail(at, "needs a \"body\": a robot link or a box");
    push.body = p["body"].get<std::string>();
    if (!p.contains("force")) fail(at, "needs a \"force\" [x, y, z] in N");
    push.force = vector3(p["force"], at + ".force");
    for (const char* key : {"from", "until"})
      if (!p.contains(key) || !p[key].is_number() || p[key].get<double>() < 0)
        fail(at, std::string("needs \"") + key + "\": a simulated time >= 0 (s)");
    push.from = p["from"].get<double>();
    push.until = p["until"].get<double>();
    if (push.until <= push.from) fail(at, "\"until\" must be later than \"from\"");
    out.push_back(push);
  }
  return out;
}

}  // namespace

Scene Scene::robotOnly(const std::filesystem::path& urdf) {
  Scene s;
  s.robot = urdf;
  return s;
}

Expected<Scene> Scene::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return Error{file.string() + ": cannot read the scene file"};
  std::ostringstream text;
  text << in.rdbuf();
  const std::string name = file.string();
  try {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
      fail(name, e.what());  // nlohmann names the line and column
    }
    if (!j.is_object()) fail(name, "expected a JSON object");
    allowOnly(
        j, {"comment", "robot", "basePose", "initialJoints", "tables", "boxes", "seed", "pushes"},
        name);
    Scene s;
    s.file = file;
    if (!j.contains("robot") || !j["robot"].is_string())
      fail(name, "needs \"robot\": the URDF file, relative to the scene");
    s.robot = file.parent_path() / j["robot"].get<std::string>();
    if (j.contains("basePose")) s.basePose = pose(j["basePose"], name + ": basePose");
    if (j.contains("initialJoints")) {
      const auto& q = j["initialJoints"];
      if (!q.is_object()) fail(name + ": initialJoints", "expected {joint: value}");
      for (const auto& [joint, value] : q.items()) {
        if (!value.is_number()) fail(name + ": initialJoints." + joint, "expected a number");
        s.initialJoints[joint] = value.get<float>();
      }
    }
    if (j.contains("tables")) s.tables = readBoxes(j["tables"], name + ": tables", false);
    if (j.contains("boxes")) s.boxes = readBoxes(j["boxes"], name + ": boxes", true);
    if (j.contains("pushes")) s.pushes = readPushes(j["pushes"], name + ": pushes");
    if (j.contains("seed")) {
      if (!j["seed"].is_number_unsigned()) fail(name + ": seed", "expected a non-negative integer");
      s.seed = j["seed"].get<std::uint32_t>();
    }
    return s;
  } catch (const SceneError& e) {
    return Error{e.what()};
  } catch (const nlohmann::json::exception& e) {
    return Error{name + ": " + e.what()};
  }
}

}  // namespace scc::sim
