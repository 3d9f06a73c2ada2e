#include "scc/testing/ValueMatch.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace scc::testing {
namespace {

bool match(const nlohmann::json& e, const nlohmann::json& a, double tolerance) {
  if (e.is_number() && a.is_number()) {
    if (e.is_number_integer() && a.is_number_integer() && tolerance == 0) return e == a;
    double d = std::fabs(e.get<double>() - a.get<double>());
    return d <= tolerance;
  }
  if (e.type() != a.type()) return false;
  if (e.is_array()) {
    if (e.size() != a.size()) return false;
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (!match(e[i], a[i], tolerance)) return false;
    }
    return true;
  }
  if (e.is_object()) {
    if (e.size() != a.size()) return false;
    for (const auto& [key, value] : e.items()) {
      auto it = a.find(key);
      if (it == a.end() || !match(value, *it, tolerance)) return false;
    }
    return true;
  }
  return e == a;
}

}  // namespace

bool valuesMatch(std::string_view expected, std::string_view actual, double tolerance) {
  nlohmann::json e = nlohmann::json::parse(expected, nullptr, false);
  nlohmann::json a = nlohmann::json::parse(actual, nullptr, false);
  if (e.is_discarded() || a.is_discarded()) return false;
  return match(e, a, tolerance);
}

}  // namespace scc::testing
