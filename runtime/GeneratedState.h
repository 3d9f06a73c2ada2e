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

#include "runtime/Condition.h"
#include "runtime/GeneratedAccess.h"
#include "runtime/StatechartContext.h"
#include "runtime/Types.h"
#include "runtime/UserState.h"
