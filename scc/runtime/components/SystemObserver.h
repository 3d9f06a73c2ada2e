#pragma once
// Timers and counters as datafields: ArmarX's SystemObserver.
#include "scc/runtime/components/Observer.h"

namespace scc::components {

class SystemObserver : public Observer {};

}  // namespace scc::components
