// The wire protocol of distributed statecharts (paper 3.3.7): a group's RemoteStateOfferer
// runs visits of its public states for callers in other processes. Values cross as the plain
// JSON of scc/io/ValueCodec.h with their type's short name: the receiver checks them against
// its own parameter tables, exactly like a local mapping, and no Slice mirror of every value
// type has to be kept in step with the model.
#pragma once

#include <Ice/Identity.ice>
#include <Ice/BuiltinSequences.ice>

module scc
{
module wire
{
    struct Param
    {
        string name;
        string type;   // model::Type::docName(): "int", "List(Vector3)", ...
        string json;   // json::encodePlainValue
    }
    sequence<Param> Params;

    // The caller's side of a visit: served by an object adapter of the caller on the
    // connection it made (bidirectional), so that the offerer needs no way back of its own.
    interface VisitCallback
    {
        // The visit ended with `event` (an end state's event, or "Failure" with a reason).
        void finished(long visit, string event, Params outputs, string reason);
        // A watched visit's active states ("Target/Sub/Leaf", the visited state first), sent
        // when they changed, at most every 100 ms (for scc run --monitor). One may arrive after
        // finished(): the visit is over then, and it is dropped.
        void progress(long visit, Ice::StringSeq active);
    }

    interface RemoteStateOfferer
    {
        idempotent string groupName();
        idempotent Ice::StringSeq publicStates();
        // Starts a visit of `state`; `visit` is the caller's id for it (finished() names it,
        // and it may arrive before this call returns). The callback is reached over the
        // connection this call came on; when that connection goes, its visits are broken.
        // With `watch` set, the callback is told of the visit's active states (progress()).
        void enter(long visit, string state, Params inputs, VisitCallback* callback,
                   optional(1) bool watch);
        // The caller left the parent: break the visit there (its onBreak runs).
        void breakVisit(long visit);
        // An event for the visit's top state, as raised by its active substate; false if the
        // visit is over (the event is dropped).
        bool sendEvent(long visit, string event, Params params);
        idempotent void ping();
        // A plain twoway round trip of a chosen size, for the benchmarks (bench/remote): the
        // baseline a remote state's enter-and-finish is compared with.
        idempotent Ice::ByteSeq echo(Ice::ByteSeq payload, int replyBytes);
    }

    // Well-known objects (components) in the launcher's locator; under IceGrid the
    // descriptor declares them instead.
    interface ObjectRegistry
    {
        void addObject(Object* proxy);
        void removeObject(Ice::Identity id);
    }
}
}
