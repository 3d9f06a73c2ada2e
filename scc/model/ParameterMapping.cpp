#include "scc/model/ParameterMapping.h"

namespace scc::model {

SourceType parseSourceType(std::string_view text) {
  if (text == "Parent") return SourceType::Parent;
  if (text == "Output") return SourceType::Output;
  if (text == "Event") return SourceType::Event;
  if (text == "Value") return SourceType::Value;
  if (text == "DataField") return SourceType::DataField;
  return SourceType::Unknown;
}

std::string_view sourceTypeName(SourceType type) {
  switch (type) {
    case SourceType::Parent:
      return "Parent";
    case SourceType::Output:
      return "Output";
    case SourceType::Event:
      return "Event";
    case SourceType::Value:
      return "Value";
    case SourceType::DataField:
      return "DataField";
    case SourceType::Unknown:
      break;
  }
  return "?";
}

}  // namespace scc::model
