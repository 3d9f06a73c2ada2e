// libFuzzer target over condition expressions (<Condition expression="...">, the ext
// Conditions of a state): the whole input is the expression. Beyond the properties of
// FuzzChecks.h, a parsed term is printed back as text and must parse again to the same
// literals and the same truth table (on a few assignments), so that the parser neither
// drops nor invents structure.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "FuzzChecks.h"
#include "scc/model/ConditionExpression.h"

namespace {

using scc::model::ConditionTerm;
using scc::model::Literal;
using scc::model::LiteralArgument;

bool plainName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == ':';
    if (!ok) return false;
  }
  return true;
}

std::string segment(const std::string& s) {
  return plainName(s) ? s : "\"" + s + "\"";
}

std::string argument(const LiteralArgument& a) {
  switch (a.kind) {
    case LiteralArgument::Kind::String:
      return "\"" + a.text + "\"";
    case LiteralArgument::Kind::Parameter:
      return "$" + a.text;
    case LiteralArgument::Kind::Bool:
      return a.boolean ? "true" : "false";
    case LiteralArgument::Kind::Number:
      break;
  }
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, a.number);  // shortest, reads back
  return std::string(buf, end);
}

// Parentheses only where the grammar needs them, so the text nests no deeper than the input.
std::string print(const ConditionTerm& t, std::uint32_t index) {
  const ConditionTerm::Node& n = t.nodes[index];
  switch (n.op) {
    case ConditionTerm::Op::Literal: {
      const Literal& l = t.literals[n.literal];
      std::string s = segment(l.field.observer) + "." + segment(l.field.channel) + "." +
                      segment(l.field.datafield) + " " +
                      std::string(scc::model::checkKindName(l.check)) + "(";
      for (std::size_t i = 0; i < l.args.size(); ++i)
        s += (i == 0 ? "" : ", ") + argument(l.args[i]);
      return s + ")";
    }
    case ConditionTerm::Op::Not: {
      const ConditionTerm::Op child = t.nodes[n.children.at(0)].op;
      std::string inner = print(t, n.children[0]);
      bool wrap = child == ConditionTerm::Op::And || child == ConditionTerm::Op::Or;
      return wrap ? "!(" + inner + ")" : "!" + inner;
    }
    case ConditionTerm::Op::And:
    case ConditionTerm::Op::Or: {
      std::string s;
      const char* sep = n.op == ConditionTerm::Op::And ? " && " : " || ";
      for (std::size_t i = 0; i < n.children.size(); ++i) {
        std::string inner = print(t, n.children[i]);
        bool wrap =
            n.op == ConditionTerm::Op::And && t.nodes[n.children[i]].op == ConditionTerm::Op::Or;
        s += (i == 0 ? "" : sep) + (wrap ? "(" + inner + ")" : inner);
      }
      return s;
    }
  }
  return {};
}

bool sameArgument(const LiteralArgument& a, const LiteralArgument& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case LiteralArgument::Kind::Number:
      return (std::isnan(a.number) && std::isnan(b.number)) || a.number == b.number;
    case LiteralArgument::Kind::Bool:
      return a.boolean == b.boolean;
    default:
      return a.text == b.text;
  }
}

bool sameLiteral(const Literal& a, const Literal& b) {
  if (a.field.str() != b.field.str() || a.check != b.check || a.args.size() != b.args.size())
    return false;
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (!sameArgument(a.args[i], b.args[i])) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(bytes), size);
  scc::fuzz::checkCondition(text);
  auto term = scc::model::parseConditionTerm(text);
  if (!term) return 0;
  std::string printed = print(*term, term->root());
  auto again = scc::model::parseConditionTerm(printed);
  if (!again) {
    scc::fuzz::violated(
        "a condition printed back does not parse",
        std::string(text) + "\nprinted as\n" + printed + "\n" + again.error().message);
  }
  if (again->literals.size() != term->literals.size())
    scc::fuzz::violated("a condition printed back has other literals",
                        std::string(text) + "\n" + printed);
  for (std::size_t i = 0; i < term->literals.size(); ++i) {
    if (!sameLiteral(term->literals[i], again->literals[i]))
      scc::fuzz::violated("a condition printed back has another literal",
                          std::string(text) + "\n" + printed);
  }
  // A few assignments, from a hash of the input so that a run is reproducible.
  std::uint64_t h = 1469598103934665603ULL;
  for (char c : text)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  std::vector<bool> values(term->literals.size());
  for (int round = 0; round < 8; ++round) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      h = h * 6364136223846793005ULL + 1442695040888963407ULL;
      values[i] = (h >> 63) != 0;
    }
    if (term->evaluate(values) != again->evaluate(values))
      scc::fuzz::violated("a condition printed back evaluates differently",
                          std::string(text) + "\n" + printed);
  }
  return 0;
}
