#pragma once
// The ODE side of a World (internal: only World.cpp includes it). Not thread-safe: every call,
// construction and destruction included, must hold lockOde() (OdeLibrary.h).
// World calls it from the stepping thread only (and from addRobot before stepping starts).
// Takes and returns API units (mm, rad, kg, N, Nm, s); everything inside is SI, as ODE wants.
#include <ode/ode.h>

#include <Eigen/Geometry>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scc/sim/RobotModel.h"
#include "scc/sim/Snapshot.h"
#include "scc/sim/World.h"
#include "scc/sim/WrenchFilter.h"

namespace scc::sim {

class OdePhysics {
 public:
  explicit OdePhysics(const WorldOptions& options);
  ~OdePhysics();
  OdePhysics(const OdePhysics&) = delete;
  OdePhysics& operator=(const OdePhysics&) = delete;

  void addRobot(std::shared_ptr<const RobotModel> model, const Eigen::Isometry3f& basePose,
                const JointValues& initial);
  // massKg is ignored for a static object.
  void addObject(const std::string& name, const Eigen::Vector3f& size, float massKg, bool isStatic,
                 const Eigen::Isometry3f& pose);
  void setObjectPose(const std::string& name, const Eigen::Isometry3f& pose);
  void removeObject(const std::string& name);

  // Joints by slot (RobotModel::movableJoints() order).
  void setJointMode(int slot, JointMode mode);
  void setJointTarget(int slot, float target);
  void setJointVelocity(int slot, float velocity);
  void setJointTorque(int slot, float torque);
  void setPlatformVelocity(float vx, float vy, float omega);
  void setPlatformTarget(float x, float y, float yaw);
  void stopPlatform();
  // Hands by index (RobotModel::hands() order); shape indexes the hand's shapes map.
  void setHand(int hand, HandState::Command command, int shape);
  // A force (N, world frame) on the body of a robot link or a dynamic object, at its centre of
  // mass, applied on every step until it is set to zero (World::setExternalForce).
  void setExternalForce(const std::string& name, const Eigen::Vector3f& force);

  void step();
  // Writes the current state into `out`, reusing its storage (no allocation once sized).
  void fillSnapshot(Snapshot& out);

 private:
  struct Object;
  // What a geom belongs to (dGeomSetData), read by the collision callback.
  struct GeomTag {
    enum class Kind { Static, Object, RobotLink } kind = Kind::Static;
    Object* object = nullptr;
    int link = -1;
  };
  struct Object {
    std::string name;
    dBodyID body = nullptr;  // null for a static object
    dGeomID geom = nullptr;
    bool isStatic = false;
    int heldBy = -1;              // hand index
    std::uint32_t touchedBy = 0;  // bit per hand whose finger links touched it this step
    GeomTag tag;
  };
  struct JointSlot {
    int modelJoint = -1;
    dJointID joint = nullptr;
    bool prismatic = false;
    double toOde = 1;  // API unit -> ODE unit (mm -> m for prismatic)
    bool limited = false;
    bool odeStops = false;        // the limits are also ODE joint stops
    double lower = 0, upper = 0;  // ODE units
    double maxVelocity = 0, maxEffort = 0;
    JointMode mode = JointMode::Position;
    double target = 0, velocity = 0, torque = 0;  // commands, ODE units
    double q = 0, qd = 0, tau = 0;                // state, ODE units (q unwrapped for hinges)
    double lastRaw = 0;
    dJointFeedback feedback{};
  };
  struct SensorSlot {
    dJointID joint = nullptr;
    dJointFeedback feedback{};
    int frameLink = -1;
    Eigen::Isometry3d frameOffset = Eigen::Isometry3d::Identity();  // m
    WrenchFilter filter{1};  // of the readings in the sensor frame
  };
  struct HandSlot {
    const Hand* hand = nullptr;
    std::vector<int> fingerSlots;
    std::vector<std::string> shapeNames;
    HandState::Command command = HandState::Command::Open;
    int shape = -1;
    double commandTime = 0;
    bool closed = false;
    Object* held = nullptr;
    dJointID attachment = nullptr;
    int graspBody = -1;
  };

  void applyExternalForces();
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void collide(dGeomID a, dGeomID b);
  void applyControllers();
  static bool restsOnStop(const JointSlot& j);
  void updatePlatform();
  void readJoints();
  void readSensors();
  void wakeObjects();
  void updateHands();
  void attach(HandSlot& hand, Object& object);
  void release(HandSlot& hand);
  Object& object(const std::string& name);
  Eigen::Isometry3d bodyPose(int body) const;
  Eigen::Isometry3d linkPose(int link) const;
  void rebuildLayout();

  WorldOptions options_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  unsigned long random_ = 0;  // this world's state of ODE's random generator
  double time_ = 0;
  std::uint64_t steps_ = 0;

  std::shared_ptr<const RobotModel> model_;
  std::vector<dBodyID> bodies_;                // index 0: the root (kinematic) body
  std::vector<int> linkBody_;                  // link -> body
  std::vector<Eigen::Isometry3d> bodyToLink_;  // link -> its frame in its body's frame (m)
  std::deque<JointSlot> joints_;               // deque: feedback addresses must not move
  std::deque<SensorSlot> sensors_;
  std::vector<HandSlot> hands_;
  std::vector<std::uint32_t> fingerHands_;  // link -> bit per hand whose finger link it is
  std::deque<GeomTag> robotTags_;
  std::vector<dGeomID> robotGeoms_;

  enum class PlatformMode { Idle, Velocity, Target };
  PlatformMode platformMode_ = PlatformMode::Idle;
  Eigen::Vector3d platformCommand_ =
      Eigen::Vector3d::Zero();                                // vx, vy (m/s, platform frame), omega
  Eigen::Vector3d platformTarget_ = Eigen::Vector3d::Zero();  // x, y (m), yaw
  Eigen::Vector3d platformVelocity_ = Eigen::Vector3d::Zero();  // as applied, platform frame

  std::vector<std::unique_ptr<Object>> objects_;           // in the order added
  std::map<std::string, Eigen::Vector3d> externalForces_;  // by link or object name, N
  GeomTag groundTag_;
  dGeomID ground_ = nullptr;

  std::shared_ptr<const SnapshotLayout> layout_ = std::make_shared<SnapshotLayout>();
  bool layoutDirty_ = true;
  std::vector<Eigen::Isometry3d> bodyPoses_;  // scratch for fillSnapshot
};

}  // namespace scc::sim
