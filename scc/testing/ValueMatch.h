#pragma once
// Whether an output's value is the one a test expects: the same JSON, except that numbers may
// differ by a tolerance, alone or as the components of a vector, a pose or a list.
#include <string>
#include <string_view>

namespace scc::testing {

// Both are JSON texts in the plain encoding (scc-run(1), RESULT). An integer and a floating
// number of the same value match (1 and 1.0); object keys match in any order.
bool valuesMatch(std::string_view expected, std::string_view actual, double tolerance);

}  // namespace scc::testing
