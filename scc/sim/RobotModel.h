#pragma once
// A robot as the simulation and the skills see it: the URDF tree (links, joints, collision shapes,
// inertia, limits) plus the side file `<robot>.robot.json` with what URDF cannot say (kinematic
// chains, TCP frames, hands, force/torque sensors, platform, head). Immutable once loaded, so one
// model can be shared by threads (the world, the robot state component, a TCP controller).
//
// Units everywhere in this API: mm, rad, kg, N, Nm, s. Lengths read from URDF (metres) are
// converted on load; inertia tensors stay in kg m^2 (only the physics uses them). Prismatic joint
// values are in mm (mm/s, N). Frames follow URDF: a joint's child frame = parent frame * origin *
// motion(q).
//
// The side file (all lengths mm, angles rad; every section optional except "name"):
//   {
//     "name": "armar",
//     "platform": {"type": "holonomic" | "fixed", "baseLink": "Platform",
//                  "maxLinearVelocity": 600, "maxAngularVelocity": 1.0},
//     "chains": {"LeftArm": {"base": "Torso", "tip": "Hand L", "tcp": "TCP L"}},
//     "tcps":   {"TCP L": {"link": "Hand L", "offset": {"xyz": [0, 0, 100], "rpy": [0, 0, 0]}}},
//     "hands":  {"LeftHand": {"fingers": ["Finger 1 L", "Finger 2 L"],
//                             "open": {"Finger 1 L": 0.0, ...}, "closed": {"Finger 1 L": 1.2, ...},
//                             "shapes": {"Pinch": {"Finger 1 L": 0.6}},
//                             "graspLink": "Grasp L", "graspRadius": 40}},
//     "ftSensors": {"FT L": {"joint": "Wrist FT L", "frame": "Hand L"}},
//     "head": {"pan": "Neck Yaw", "tilt": "Neck Pitch", "camera": "Camera"}
//   }
// A chain's joints are the movable joints on the path from its base link down to its tip link, in
// that order. A hand shape names some finger joints; the others take their "open" value. An F/T
// sensor's joint must be a fixed joint (the world keeps it as a real joint to measure its load);
// its frame (a link or TCP, default the joint's child link) is where the wrench is expressed.
// "Open" and "Closed" are not allowed as shape names (the world uses them for open/close).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scc/support/Expected.h"

namespace scc::sim {

// Joint values by joint name (rad or mm); joints that are not named are at 0.
using JointValues = std::map<std::string, float>;

enum class JointType { Revolute, Continuous, Prismatic, Fixed };

struct Shape {
  enum class Kind { Box, Cylinder, Sphere };
  Kind kind = Kind::Box;
  Eigen::Vector3f size = Eigen::Vector3f::Zero();            // box: edge lengths (mm)
  float radius = 0;                                          // cylinder, sphere (mm)
  float length = 0;                                          // cylinder, along its z axis (mm)
  Eigen::Isometry3f origin = Eigen::Isometry3f::Identity();  // in the link frame (mm)
};

struct Link {
  std::string name;
  float mass = 0;                                          // kg; 0 when the URDF has no <inertial>
  Eigen::Vector3f centerOfMass = Eigen::Vector3f::Zero();  // link frame, mm
  Eigen::Matrix3f inertia = Eigen::Matrix3f::Zero();       // kg m^2 about the COM, link frame axes
  std::vector<Shape> collisions;
  int parentJoint = -1;  // index into joints(); -1 for the root
  std::vector<int> childJoints;
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parentLink = -1;
  int childLink = -1;
  Eigen::Isometry3f origin = Eigen::Isometry3f::Identity();  // child frame at q = 0, in the parent
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();           // unit, in the child (= joint) frame
  float lower = 0, upper = 0;  // position limits (rad or mm); unused for continuous and fixed
  float maxVelocity = 0;       // rad/s or mm/s; 0 = the URDF gave none (the world picks a default)
  float maxEffort = 0;         // Nm or N; 0 = none given (the world picks a default)
  [[nodiscard]] bool movable() const { return type != JointType::Fixed; }
  [[nodiscard]] bool limited() const {
    return type == JointType::Revolute || type == JointType::Prismatic;
  }
};

struct Chain {
  std::string name;
  int baseLink = -1;
  int tipLink = -1;
  std::string tcp;          // the chain's TCP frame name, or empty (then the tip link is the TCP)
  std::vector<int> joints;  // movable joints, base to tip
};

struct TcpFrame {
  std::string name;
  int link = -1;
  Eigen::Isometry3f offset = Eigen::Isometry3f::Identity();  // in the link frame (mm)
};

struct Hand {
  std::string name;
  std::vector<int> fingerJoints;
  std::vector<float> open, closed;                   // per finger joint
  std::map<std::string, std::vector<float>> shapes;  // per finger joint, complete
  int graspLink = -1;
  float graspRadius = 0;         // mm around the grasp link's origin
  std::vector<int> fingerLinks;  // links moved by the finger joints (their subtrees)
};

struct ForceTorqueSensor {
  std::string name;
  int joint = -1;     // a fixed joint
  std::string frame;  // a link or TCP frame
};

struct Platform {
  enum class Type { Fixed, Holonomic };
  Type type = Type::Fixed;
  int baseLink = -1;               // the URDF root link
  float maxLinearVelocity = 500;   // mm/s, for the platform's position controller
  float maxAngularVelocity = 1.0;  // rad/s
};

struct Head {
  int pan = -1, tilt = -1;  // joints
  std::string camera;       // frame
};

class RobotModel {
 public:
  // Reads `urdf` and the side file next to it (`x.urdf` -> `x.robot.json`). Errors name the file
  // and what is wrong; nothing is thrown for a bad file.
  static Expected<RobotModel> load(const std::filesystem::path& urdf);
  static Expected<RobotModel> load(const std::filesystem::path& urdf,
                                   const std::filesystem::path& sideFile);
  // From text (tests); `urdfName`/`sideName` are used in error messages.
  static Expected<RobotModel> fromStrings(const std::string& urdfXml, const std::string& sideJson,
                                          const std::string& urdfName = "<urdf>",
                                          const std::string& sideName = "<side file>");

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::vector<Link>& links() const { return links_; }
  [[nodiscard]] const std::vector<Joint>& joints() const { return joints_; }
  // Movable joints (depth first from the root, siblings by name): the order of joint arrays in the
  // world's snapshots.
  [[nodiscard]] const std::vector<int>& movableJoints() const { return movable_; }
  [[nodiscard]] std::vector<std::string> movableJointNames() const;
  [[nodiscard]] int rootLink() const { return root_; }
  [[nodiscard]] std::optional<int> linkIndex(const std::string& name) const;
  [[nodiscard]] std::optional<int> jointIndex(const std::string& name) const;
  [[nodiscard]] const std::map<std::string, Chain>& chains() const { return chains_; }
  [[nodiscard]] const std::map<std::string, TcpFrame>& tcps() const { return tcps_; }
  [[nodiscard]] const std::map<std::string, Hand>& hands() const { return hands_; }
  [[nodiscard]] const std::map<std::string, ForceTorqueSensor>& forceTorqueSensors() const {
    return ftSensors_;
  }
  [[nodiscard]] const Platform& platform() const { return platform_; }
  [[nodiscard]] const std::optional<Head>& head() const { return head_; }
  // Things that were read but ignored (mesh collisions, floating joints turned fixed, ...).
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

  // ---- Forward kinematics (RobotKinematics.cpp), from the model alone, thread-safe ----
  // Frames are link names and TCP names.
  [[nodiscard]] std::vector<std::string> frames() const;
  [[nodiscard]] bool hasFrame(const std::string& frame) const;
  // Global pose (mm) of a frame for joint values and the pose of the root link. Throws
  // std::out_of_range for an unknown frame.
  [[nodiscard]] Eigen::Matrix4f framePose(
      const std::string& frame, const JointValues& q,
      const Eigen::Matrix4f& basePose = Eigen::Matrix4f::Identity()) const;
  // The same with joint values by joint index (size joints().size(); fixed joints ignored): the
  // fast path for controllers that call it every cycle.
  [[nodiscard]] Eigen::Matrix4f framePose(
      const std::string& frame, std::span<const float> q,
      const Eigen::Matrix4f& basePose = Eigen::Matrix4f::Identity()) const;
  // Every link's global pose, by link index.
  [[nodiscard]] std::vector<Eigen::Isometry3f> linkPoses(std::span<const float> q,
                                                         const Eigen::Isometry3f& basePose) const;
  // Joint values by index from a map (unknown names are ignored, missing joints are 0).
  [[nodiscard]] std::vector<float> jointVector(const JointValues& q) const;

  // The geometric Jacobian (6 x n, n = chain joints) of a frame driven by a chain, in the global
  // frame: rows 0-2 the linear velocity of the frame origin (mm/s per rad/s, or per mm/s for a
  // prismatic joint), rows 3-5 the angular velocity (rad/s). `frame` empty = the chain's TCP (or
  // its tip link). A chain joint that does not move the frame gives a zero column. Throws
  // std::out_of_range for an unknown chain or frame.
  [[nodiscard]] Eigen::Matrix<float, 6, Eigen::Dynamic> jacobian(
      const std::string& chain, const JointValues& q,
      const Eigen::Matrix4f& basePose = Eigen::Matrix4f::Identity(),
      const std::string& frame = "") const;
  [[nodiscard]] Eigen::Matrix<float, 6, Eigen::Dynamic> jacobian(
      const std::string& chain, std::span<const float> q,
      const Eigen::Matrix4f& basePose = Eigen::Matrix4f::Identity(),
      const std::string& frame = "") const;
  // Names of a chain's joints, base to tip. Throws std::out_of_range for an unknown chain.
  [[nodiscard]] std::vector<std::string> chainJointNames(const std::string& chain) const;

  // A frame as (link, offset in the link); nullopt for an unknown name.
  [[nodiscard]] std::optional<std::pair<int, Eigen::Isometry3f>> resolveFrame(
      const std::string& frame) const;
  // True if `ancestor` is `link` or lies on the path from the root to `link`.
  [[nodiscard]] bool isAncestor(int ancestor, int link) const;

 private:
  friend class UrdfTreeReader;
  friend class SideFileReader;
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> movable_;
  int root_ = -1;
  std::map<std::string, int> linkIndex_, jointIndex_;
  std::map<std::string, Chain> chains_;
  std::map<std::string, TcpFrame> tcps_;
  std::map<std::string, Hand> hands_;
  std::map<std::string, ForceTorqueSensor> ftSensors_;
  Platform platform_;
  std::optional<Head> head_;
  std::vector<std::string> warnings_;
};

// Pose helpers shared by the simulation (mm, rad).
Eigen::Isometry3f poseFromXyzRpy(const Eigen::Vector3f& xyz, const Eigen::Vector3f& rpy);
inline Eigen::Matrix4f toMatrix(const Eigen::Isometry3f& pose) {
  return pose.matrix();
}
inline Eigen::Isometry3f toIsometry(const Eigen::Matrix4f& pose) {
  return Eigen::Isometry3f(pose);
}

}  // namespace scc::sim
