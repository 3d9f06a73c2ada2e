#pragma once
// Parameters on the wire: plain JSON (scc/io/ValueCodec.h) with the type's short name. The
// receiver parses each value with the type the sender gave and checks it against its own
// tables (a wrong type is the same Failure as in a local mapping).
#include <cstddef>
#include <optional>
#include <string>

#include <Ice/Ice.h>

#include "scc/runtime/RemoteStates.h"
#include "scc/wire/RemoteStateOfferer.h"

namespace scc::wire {

Params encodeParams(const runtime::RemoteStates::Parameters& params);
// Values that do not parse are left out and named in `error`.
runtime::RemoteStates::Parameters decodeParams(const Params& params, std::string& error);

// Ice.MessageSizeMax of `communicator` in bytes; 0 when there is no limit.
std::size_t messageSizeLimit(const Ice::Communicator& communicator);

// Ice refuses a message over Ice.MessageSizeMax on the receiving side by closing the
// connection, which the sender cannot tell from a crash. So the sender checks first: the
// reason to fail with when `params` (with room for the rest of the message) would be over the
// limit of `communicator`, else nothing. `what`: "the inputs of state 'G::S'".
std::optional<std::string> overMessageLimit(const Params& params,
                                            const Ice::Communicator& communicator,
                                            const std::string& what);

}  // namespace scc::wire
