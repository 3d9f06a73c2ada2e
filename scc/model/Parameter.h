#pragma once
// A state parameter (input, output or local) with its per-profile default values. The JSON of
// a default is kept as written; the value codec (scc/io) parses it when needed.
#include <optional>
#include <string>
#include <vector>

#include "scc/model/Type.h"
#include "scc/support/SourceLocation.h"

namespace scc::model {

struct DefaultValue {
  std::optional<std::string> profile;   // absent: the default for every profile
  std::string value;                    // JSON text, as written
  std::optional<std::string> docValue;  // display text only
  SourceLoc loc;
};

struct Parameter {
  std::string name;
  std::string type;                    // the type attribute as written
  std::optional<std::string> docType;  // the docType attribute as written
  std::string optionalText = "no";     // "yes" | "no", as written
  std::optional<std::string> description;
  std::vector<DefaultValue> defaults;
  SourceLoc loc;

  [[nodiscard]] bool isOptional() const { return optionalText == "yes" || optionalText == "true"; }
  // The parsed type (invalid if unknown).
  [[nodiscard]] Type parsedType() const { return Type::parse(type); }
};

enum class ParameterKind { Input, Output, Local };

}  // namespace scc::model
