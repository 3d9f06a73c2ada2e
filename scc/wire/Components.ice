// Robot components over Ice (paper 3.3.6, 5.1), mirroring runtime/components/*.h, so that a
// group's offerer can use the units of a simulation (or robot) in another process. Units are
// commanded with setpoints (sending one twice changes nothing more), so those operations are
// idempotent and Ice may retry them; reads are idempotent anyway. Conditions are evaluated in
// the observers' process (the observer evaluates its literals there, only changes travel);
// other processes install them through Conditions.ice.
#pragma once

#include <Ice/BuiltinSequences.ice>

module scc
{
module wire
{
    enum ControlMode { Position, Velocity, Torque }
    dictionary<string, ControlMode> ControlModeMap;
    dictionary<string, float> FloatMap;

    // A bad argument (unknown joint, hand, shape, chain, sensor): std::invalid_argument on the
    // caller's side, as it is in-process, so a typo fails the state at once.
    exception InvalidArgument { string reason; }
    // An unknown frame: std::out_of_range on the caller's side.
    exception OutOfRange { string reason; }

    struct Vector3f { float x; float y; float z; }
    // A rigid pose in the world (mm): the position and the frame's axes (the rotation
    // matrix's columns), i.e. the top 3x4 block of the homogeneous matrix, so a pose crosses
    // exactly, without a round trip through a quaternion.
    struct Pose
    {
        Vector3f position;
        Vector3f xAxis;
        Vector3f yAxis;
        Vector3f zAxis;
    }

    // A datafield's value: its type's short name and plain JSON, as remote states' parameters
    // travel (scc/json/ValueCodec.h), so every type of scc-format(5) crosses without a Slice
    // mirror.
    struct TypedValue
    {
        string type;
        string json;
    }

    interface KinematicUnit
    {
        idempotent Ice::StringSeq jointNames();
        void requestJoints(Ice::StringSeq joints) throws InvalidArgument;
        void releaseJoints(Ice::StringSeq joints) throws InvalidArgument;
        idempotent void switchControlMode(ControlModeMap modes) throws InvalidArgument;
        idempotent void setJointAngles(FloatMap angles) throws InvalidArgument;
        idempotent void setJointVelocities(FloatMap velocities) throws InvalidArgument;
        idempotent void setJointTorques(FloatMap torques) throws InvalidArgument;
    }

    interface HandUnit
    {
        idempotent Ice::StringSeq hands();
        idempotent Ice::StringSeq shapeNames(string hand) throws InvalidArgument;
        idempotent void open(string hand) throws InvalidArgument;
        idempotent void close(string hand) throws InvalidArgument;
        idempotent void setShape(string hand, string shape) throws InvalidArgument;
        idempotent bool isClosed(string hand) throws InvalidArgument;
        idempotent bool isOpen(string hand) throws InvalidArgument;
        idempotent string heldObject(string hand) throws InvalidArgument;
    }

    interface PlatformUnit
    {
        // mm/s and rad/s until stop() or another command.
        idempotent void move(float vx, float vy, float omega);
        idempotent void moveTo(float x, float y, float yaw, float positionalAccuracy,
                               float orientationalAccuracy);
        idempotent void stop();
    }

    interface TCPControlUnit
    {
        idempotent Ice::StringSeq chains();
        idempotent void setTCPVelocity(string chain, Vector3f linear, Vector3f angular)
            throws InvalidArgument;
        idempotent void moveTCPTo(string chain, Pose pose, bool orientation) throws InvalidArgument;
        idempotent void stop(string chain) throws InvalidArgument;
        idempotent Pose tcpPose(string chain) throws InvalidArgument;
        idempotent bool isMoving(string chain) throws InvalidArgument;
    }

    interface RobotStateComponent
    {
        idempotent string robotName();
        idempotent Ice::StringSeq frames();
        idempotent string rootFrame();
        idempotent Pose globalPose(string frame) throws OutOfRange;
        idempotent FloatMap jointAngles();
    }

    // Datafields "channel.datafield" of an observer (paper 3.3.3.1).
    interface Observer
    {
        idempotent string observerName();
        idempotent Ice::StringSeq channels();
        idempotent Ice::StringSeq datafields(string channel);
        // Unset when the channel or the datafield does not exist.
        idempotent optional(1) TypedValue getDatafield(string channel, string datafield);
    }

    interface KinematicUnitObserver extends Observer
    {
        // Snapshots of the channels jointangles, jointvelocities and jointtorques.
        idempotent FloatMap jointAngles();
        idempotent FloatMap jointVelocities();
        idempotent FloatMap jointTorques();
    }

    interface ForceTorqueObserver extends Observer
    {
        idempotent Vector3f force(string sensor) throws InvalidArgument;
        idempotent Vector3f torque(string sensor) throws InvalidArgument;
    }

    interface ObjectMemoryObserver extends Observer
    {
        idempotent Ice::StringSeq objects();
        // Unset for an object the memory does not know.
        idempotent optional(1) Pose objectPose(string object);
    }
}
}
