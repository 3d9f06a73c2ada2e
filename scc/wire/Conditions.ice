// Conditions over Ice (paper 3.3.3.1, Box 1): a state in an offerer installs a condition on the
// observers of the process that has them (scc run --sim-offerers serves this as the well-known
// object "conditionHandler"). The observers evaluate the literals where the sensor data is and
// send only truth changes to the condition handler there; what travels to the offerer is one
// call per firing of the term.
#pragma once

#include <scc/wire/Components.ice>

module scc
{
module wire
{
    // The condition could not be installed (an unknown observer or datafield, a bad argument):
    // the installing state fails with this reason, as it does in-process.
    exception ConditionRefused { string reason; }

    // The values of the state's parameters that the term's $-arguments name.
    dictionary<string, TypedValue> ConditionParameters;

    // Lives in the installing process. `cookie` is the one that process gave to install().
    interface ConditionListener
    {
        void fired(long cookie);
    }

    interface ConditionHandler
    {
        // Returns a handle for remove(). The listener hears `cookie` each time the term becomes
        // true (maybe at once, when it is true on installing).
        long install(string statePath, string expression, ConditionParameters parameters,
                     long cookie, ConditionListener* listener) throws ConditionRefused;
        idempotent void remove(long handle);
    }
}
}
