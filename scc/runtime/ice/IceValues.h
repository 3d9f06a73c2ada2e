#pragma once
// Parameters on the wire: plain JSON (scc/io/ValueCodec.h) with the type's short name. The
// receiver parses each value with the type the sender gave and checks it against its own
// tables (a wrong type is the same Failure as in a local mapping).
#include <string>

#include "scc/runtime/RemoteStates.h"
#include "scc/runtime/ice/RemoteStateOfferer.h"

namespace scc::wire {

Params encodeParams(const runtime::RemoteStates::Parameters& params);
// Values that do not parse are left out and named in `error`.
runtime::RemoteStates::Parameters decodeParams(const Params& params, std::string& error);

}  // namespace scc::wire
