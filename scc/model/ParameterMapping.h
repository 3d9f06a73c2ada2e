#pragma once
// A row of a ParameterMappings list: copies one value into a parameter when a transition fires.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/support/SourceLocation.h"

namespace scc::model {

enum class SourceType { Parent, Output, Event, Value, DataField, Unknown };

SourceType parseSourceType(std::string_view text);
std::string_view sourceTypeName(SourceType type);

struct ParameterMapping {
  std::string sourceTypeText;  // as written
  std::string from;
  std::string to;
  std::optional<std::string> convert;  // ext: a named conversion
  std::optional<std::string> value;    // ext: JSON for sourceType="Value"
  SourceLoc loc;

  [[nodiscard]] SourceType sourceType() const { return parseSourceType(sourceTypeText); }
};

using ParameterMappingList = std::vector<ParameterMapping>;

}  // namespace scc::model
