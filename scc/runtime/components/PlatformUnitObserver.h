#pragma once
// The platform's pose as datafields: ArmarX's PlatformUnitObserver.
#include "scc/runtime/components/Observer.h"

namespace scc::components {

class PlatformUnitObserver : public Observer {};

}  // namespace scc::components
