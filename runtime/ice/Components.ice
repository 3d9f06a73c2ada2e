// Robot components over Ice (paper 3.3.6, 5.1), mirroring runtime/components/*.h, so that a
// group's offerer can use the units of a simulation (or robot) in another process.
#pragma once

#include <Ice/BuiltinSequences.ice>

module scc
{
module wire
{
    enum ControlMode { Position, Velocity, Torque }
    dictionary<string, ControlMode> ControlModeMap;
    dictionary<string, float> FloatMap;

    interface KinematicUnit
    {
        idempotent Ice::StringSeq jointNames();
        void requestJoints(Ice::StringSeq joints);
        void releaseJoints(Ice::StringSeq joints);
        void switchControlMode(ControlModeMap modes);
        void setJointAngles(FloatMap angles);
        void setJointVelocities(FloatMap velocities);
        void setJointTorques(FloatMap torques);
    }
}
}
