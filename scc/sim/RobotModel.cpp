#include "scc/sim/RobotModel.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scc/sim/RobotModelReaders.h"

namespace scc::sim {

namespace {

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

}  // namespace

Expected<RobotModel> RobotModel::fromStrings(const std::string& urdfXml,
                                             const std::string& sideJson,
                                             const std::string& urdfName,
                                             const std::string& sideName) {
  try {
    RobotModel model;
    readUrdfTree(urdfXml, urdfName, model);
    readSideFile(sideJson, sideName, urdfName, model);
    return model;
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
