#pragma once
// A simulated world (ODE inside): one robot built from a RobotModel, static tables, box objects,
// a ground plane, gravity, contacts with friction, and per-joint position/velocity/torque control.
// Units at this API: mm, rad, kg, N, Nm, s (ODE works in metres inside).
//
// Threads. One thread steps the world (step(), usually the Simulation runner); any thread may
// call the commands and read the state at the same time:
//  - Commands (add/move/remove objects, joint modes and set-points, platform, hands) are checked
//    on the caller's thread (std::invalid_argument for unknown names, std::logic_error when the
//    robot lacks the part), queued under a mutex, and applied in call order at the start of the
//    next step. Nothing a command does is visible before that step has run.
//  - snapshot() returns a copy of the state published after the last step (consistent: all of it
//    from the same step). hasObject()/objectNames() answer from the command side and include
//    objects whose addition is still queued.
//  - onStep() callbacks run on the stepping thread after every step, with that step's snapshot;
//    they may call commands (applied at the next step) and snapshot(), but must not call step().
//
// Determinism. For a given binary, WorldOptions (seed included) and the same commands applied at
// the same step numbers, every snapshot is bit-identical: stepping is single-threaded, nothing
// reads a clock, and commands only take effect at step boundaries. Commands issued from onStep
// callbacks (or between explicit step() calls) land on a known step and so reproduce exactly;
// commands from other threads land on whichever step starts next, which depends on timing. ODE
// keeps one random generator per process (quickstep shuffles its constraint rows with it): each
// World restores its own generator state around its step, and steps of different worlds in one
// process are serialised by a process-wide lock.
//
// Robot. The root link is the base. A holonomic platform (side file) is a kinematic ODE body:
// it follows the commanded velocity exactly and is not pushed back by the arms' reactions or by
// obstacles (like a stiff velocity-controlled platform; it does not collide with the floor or the
// tables, only with objects). A fixed base is the same body held still. Links joined by fixed
// joints are lumped into one rigid body (fewer bodies, a stiffer and faster simulation), except
// force/torque sensor joints, which stay real fixed joints so their load can be measured. The
// robot does not collide with itself. Links without mass on a movable joint get 10 g.
//
// Joint control. Every movable joint is in one mode:
//  - Position (the default, holding the initial angles): an ODE velocity motor driven by
//    v = positionGain * (target - q), clamped to the joint's velocity limit, with the effort limit
//    as the motor's maximum force; targets are clamped into the joint limits.
//  - Velocity: the motor runs at the commanded velocity (clamped to the velocity limit), slowing
//    down near a limit as if it were a position target there.
//  - Torque: the motor is off and the commanded torque (clamped to the effort limit) is applied.
// Limits are also ODE joint stops (revolute limits wider than +-pi are only enforced by the
// controller). On a stop, while the set-point does not lead off it (a position target on the
// stop, a velocity into it), the stop holds the joint and the motor rests. URDF velocity/effort
// limits of 0 mean WorldOptions' defaults.
//
// Hands (side file). open/close/setHandShape drive the finger joints (position mode) to the open,
// closed or shape values. Attachment rule, checked after every step for a hand that is not open
// and holds nothing: once the command has settled (at least `handSettleTime` after it, every
// finger is within tolerance of its target or has stalled, e.g. against the object), the nearest
// dynamic object that touches a finger link or whose centre lies within the grasp radius of the
// grasp link's origin is attached to the grasp link's body by a fixed joint; the fingers then
// hold where they are and the object stops colliding with the robot. It stays attached while the
// hand is not open; open() releases it at once. setObjectPose() and removeObject() release too.
//
// Objects. A box that rests (slower than 2 mm/s and 0.02 rad/s for 50 steps) is taken out of the
// solver (ODE's auto-disable) and stays exactly where it is until something moves it: the robot
// or another object touching it, a push (setExternalForce), or any object command (add, move,
// remove), which wakes every box.
//
// Force/torque sensors: the load the distal side exerts through the sensor joint (ODE joint
// feedback), in the sensor frame, N and Nm about the frame's origin (see Snapshot::forceTorque),
// low-passed like a real sensor's: the mean of the last forceTorqueFilterTime of steps
// (WrenchFilter.h), as one step's joint feedback jitters around the load.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "scc/sim/RobotModel.h"
#include "scc/sim/Snapshot.h"

namespace scc::sim {

class OdePhysics;  // OdePhysics.h: the ODE side, used by the stepping thread only

struct WorldOptions {
  std::uint32_t seed = 0;
  double stepSize = 0.001;                                 // s (1 kHz)
  Eigen::Vector3f gravity = Eigen::Vector3f(0, 0, -9810);  // mm/s^2
  bool groundPlane = true;                                 // z = 0
  // Quickstep. 12 iterations with over-relaxation 1.6 run twice as fast as 30 at ODE's 1.3 and
  // pass every simulation test (bench/HISTORY.md, "Simulation and conditions").
  int solverIterations = 12;    // ODE quickstep iterations
  double overRelaxation = 1.6;  // SOR factor (ODE's default is 1.3)
  bool exactSolver = false;  // dWorldStep (Dantzig LCP) instead of quickstep: exact but far slower
  float friction = 1.0f;     // Coulomb coefficient of every contact
  float positionGain = 40.0f;  // 1/s, position controller
  // For joints whose URDF gives no velocity or effort limit (0).
  float defaultMaxVelocity = 2.0f;          // rad/s
  float defaultMaxLinearVelocity = 200.0f;  // mm/s (prismatic)
  float defaultMaxEffort = 100.0f;          // Nm or N
  float platformGain = 4.0f;                // 1/s, platform position controller
  double handSettleTime = 0.05;             // s
  double forceTorqueFilterTime = 0.01;      // s: F/T sensors report their mean over this time
};

class World {
 public:
  using StepCallback = std::function<void(const Snapshot&)>;

  explicit World(const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // ---- setup (not thread-safe: before the first step, from the thread that will step) ----
  // Builds the robot with its root link at `basePose` (for a holonomic platform: on the floor,
  // only x, y and yaw are meaningful) and its joints at `initialAngles` (others at 0, clamped into
  // their limits). One robot per world; throws std::logic_error for a second one or after step().
  void addRobot(std::shared_ptr<const RobotModel> model,
                const Eigen::Matrix4f& basePose = Eigen::Matrix4f::Identity(),
                const JointValues& initialAngles = {});
  void addRobot(const RobotModel& model,
                const Eigen::Matrix4f& basePose = Eigen::Matrix4f::Identity(),
                const JointValues& initialAngles = {});
  [[nodiscard]] std::shared_ptr<const RobotModel> robot() const;  // null before addRobot

  // ---- objects (thread-safe, queued) ----
  // A static box (a table): `size` edge lengths (mm), `pose` its centre (so a table of height h
  // standing on the floor has its centre at z = h/2).
  void addTable(const std::string& name, const Eigen::Vector3f& size, const Eigen::Matrix4f& pose);
  // A dynamic box of uniform density: `size` (mm), mass (kg), pose of its centre.
  void addBox(const std::string& name, const Eigen::Vector3f& size, float massKg,
              const Eigen::Matrix4f& pose);
  // Teleports an object (velocity zeroed; a held object is released first).
  void setObjectPose(const std::string& name, const Eigen::Matrix4f& pose);
  void removeObject(const std::string& name);
  [[nodiscard]] bool hasObject(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> objectNames() const;

  // ---- robot commands (thread-safe, queued) ----
  // Switches modes without a new set-point: Position holds the current angle, Velocity holds
  // still (0), Torque applies 0.
  void setJointModes(const std::map<std::string, JointMode>& modes);
  // Each setter also switches the joints it names to its mode.
  void setJointTargets(const std::map<std::string, float>& angles);         // rad or mm
  void setJointVelocities(const std::map<std::string, float>& velocities);  // rad/s or mm/s
  void setJointTorques(const std::map<std::string, float>& torques);        // Nm or N
  // Holonomic platform only (std::logic_error otherwise). Velocities in the platform's own frame
  // (mm/s forward = its x axis, left = y; rad/s), clamped to the side file's limits; a velocity
  // replaces a target and vice versa.
  void setPlatformVelocity(float vx, float vy, float omega);
  // Drives the platform to a world pose (mm, rad) with a proportional controller within the
  // velocity limits; it stops within 1 mm and 1 mrad (Snapshot::platformMoving turns false).
  void setPlatformTarget(float x, float y, float yaw);
  void stopPlatform();
  void openHand(const std::string& hand);
  void closeHand(const std::string& hand);
  // A shape of the side file, or "Open" / "Closed". Throws std::invalid_argument for others.
  void setHandShape(const std::string& hand, const std::string& shape);
  // An external push (a hand pressing on the robot, a test's disturbance): `force` (N, world
  // frame) acts on the body of the robot link or object `name`, at its centre of mass, on every
  // step until it is set again (a zero force ends it). Links lumped into one body share it; a
  // kinematic body (a platform) and a static table ignore it. Throws std::invalid_argument for an
  // unknown name.
  void setExternalForce(const std::string& name, const Eigen::Vector3f& force);

  // ---- stepping (one thread at a time) ----
  void step(int count = 1);
  [[nodiscard]] double time() const;  // simulated seconds, thread-safe
  [[nodiscard]] std::uint64_t stepCount() const { return steps_.load(); }
  [[nodiscard]] double stepSize() const { return options_.stepSize; }
  [[nodiscard]] const WorldOptions& options() const { return options_; }

  // ---- state (thread-safe) ----
  [[nodiscard]] Snapshot snapshot() const;
  // Calls `reader` with the latest snapshot under the snapshot lock: no copy, but keep it short
  // (the stepping thread waits to publish the next one).
  void readSnapshot(const std::function<void(const Snapshot&)>& reader) const;
  // Registers a callback run after every step on the stepping thread; returns its id. Callbacks
  // run in registration order.
  int onStep(StepCallback callback);
  // Unregisters; when called from another thread it returns only after a running round of
  // callbacks is over, so the callback's captures may be destroyed afterwards. Do not call it
  // while holding a lock that a callback takes.
  void removeOnStep(int id);

 private:
  using Command = std::function<void(OdePhysics&)>;
  void enqueue(Command command);
  int movableJoint(const std::string& name) const;  // index into the snapshot's joint arrays
  int hand(const std::string& name) const;
  void requirePlatform() const;

  WorldOptions options_;
  std::unique_ptr<OdePhysics> physics_;
  std::shared_ptr<const RobotModel> robot_;
  std::map<std::string, int> jointSlots_;  // movable joint name -> slot; fixed after addRobot
  std::atomic<std::uint64_t> steps_{0};
  std::atomic<bool> stepped_{false};
  std::atomic<std::thread::id> steppingThread_{};

  mutable std::mutex commandMutex_;
  std::vector<Command> pending_;
  std::set<std::string> objectNames_;

  Snapshot back_;  // the stepping thread's
  mutable std::mutex snapshotMutex_;
  Snapshot front_;

  std::mutex callbackMutex_;
  std::shared_ptr<const std::vector<std::pair<int, StepCallback>>> callbacks_;
  int nextCallbackId_ = 1;
  std::mutex callbackRunMutex_;  // held while a round of callbacks runs
};

}  // namespace scc::sim
