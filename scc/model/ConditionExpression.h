#pragma once
// ext Conditions: a Boolean term over literals on observer datafields (paper 3.3.3.1):
//   term    := or
//   or      := and ('||' and)*
//   and     := unary ('&&' unary)*
//   unary   := '!' unary | '(' or ')' | literal
//   literal := Observer.channel.datafield check '(' [arg (',' arg)*] ')'
//   arg     := number | "string" | $parameter | true | false
// Name segments are identifiers or "quoted" (joint names have spaces: "Elbow L").
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/support/Expected.h"

namespace scc::model {

enum class CheckKind : std::uint8_t {
  Equals,
  Larger,
  Smaller,
  InRange,
  Approx,
  MagnitudeLarger,
  MagnitudeSmaller,
  PoseDistance,
  Updated,
  Changed,
  Valid,
};

std::optional<CheckKind> parseCheckKind(std::string_view name);
std::string_view checkKindName(CheckKind kind);
// Number of arguments a check takes.
std::size_t checkArity(CheckKind kind);

struct LiteralArgument {
  enum class Kind : std::uint8_t { Number, String, Bool, Parameter } kind = Kind::Number;
  double number = 0;
  std::string text;  // String value or parameter name (without '$')
  bool boolean = false;
};

struct DatafieldName {
  std::string observer;
  std::string channel;
  std::string datafield;
  [[nodiscard]] std::string str() const { return observer + "." + channel + "." + datafield; }
};

struct Literal {
  DatafieldName field;
  CheckKind check = CheckKind::Equals;
  std::vector<LiteralArgument> args;
  std::size_t offset = 0;  // where it starts in the expression text
};

// The term as a flat tree: nodes refer to their children by index; the last node is the root.
struct ConditionTerm {
  enum class Op : std::uint8_t { Literal, And, Or, Not };
  struct Node {
    Op op = Op::Literal;
    std::uint32_t literal = 0;            // index into literals (Op::Literal)
    std::vector<std::uint32_t> children;  // indices into nodes
  };
  std::vector<Literal> literals;
  std::vector<Node> nodes;
  [[nodiscard]] std::uint32_t root() const { return static_cast<std::uint32_t>(nodes.size() - 1); }
  // Evaluates the term given the truth value of each literal.
  [[nodiscard]] bool evaluate(const std::vector<bool>& literalValues) const;
};

// Parses a term; errors carry the byte offset of the problem.
Expected<ConditionTerm> parseConditionTerm(std::string_view text);

// Splits "Observer.channel.datafield" (segments may be quoted); nullopt if it is not three parts.
std::optional<DatafieldName> parseDatafieldName(std::string_view text);

}  // namespace scc::model
