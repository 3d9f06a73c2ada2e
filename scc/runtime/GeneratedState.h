#pragma once
// Everything the code that scc generate writes needs: the user-state API, the parameter types
// and the condition terms. User code includes the generated headers, not this one.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "scc/runtime/Condition.h"
#include "scc/runtime/GeneratedAccess.h"
#include "scc/runtime/StatechartContext.h"
#include "scc/runtime/Types.h"
#include "scc/runtime/UserState.h"
