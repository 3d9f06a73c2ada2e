#pragma once
// Properties the fuzz targets check on what scc's value codec and condition parser return,
// beyond "does not crash". A failed property aborts, so that libFuzzer keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "scc/json/ValueCodec.h"
#include "scc/model/ConditionExpression.h"
#include "scc/model/Type.h"

namespace scc::fuzz {

[[noreturn]] inline void violated(const char* what, std::string_view detail = {}) {
  std::fprintf(stderr, "scc fuzz: property violated: %s\n%.*s\n", what,
               static_cast<int>(detail.size()), detail.data());
  std::abort();
}

// Decodes `json` as a value of `type` in both encodings. A value the codec accepts has that
// type, and both encodings of it read back as the same value: scc run, test and generate write
// values with the codec and read them again.
inline void checkValue(std::string_view json, const model::Type& type) {
  (void)type.iceId();
  (void)type.docName();
  (void)json::parseAnyValue(json, type);
  auto value = json::parseArmarXValue(json, type);
  // The validator's fast path may only vouch for what the decoder accepts.
  if (json::knownValidArmarXValue(json, type) && !value) {
    violated("knownValidArmarXValue accepts a value that parseArmarXValue refuses",
             std::string(json) + "\n" + value.error().message);
  }
  if (!value) {
    if (value.error().offset > json.size()) violated("a JSON error lies past the text", json);
    return;
  }
  (void)value->toDisplayString();
  if (value->type() != type) violated("a decoded value does not have the parameter's type", json);
  std::string armarx = json::encodeArmarXValue(*value);
  auto again = json::parseArmarXValue(armarx, type);
  if (!again || !(*again == *value)) {
    violated("the ArmarX encoding of a value does not read back as the same value",
             std::string(json) + "\nwritten as\n" + armarx + "\n" +
                 (again ? "" : again.error().message));
  }
  std::string plain = json::encodePlainValue(*value);
  auto plainAgain = json::parseAnyValue(plain, type);
  if (!plainAgain || !(*plainAgain == *value)) {
    violated("the plain encoding of a value does not read back as the same value",
             std::string(json) + "\nwritten as\n" + plain + "\n" +
                 (plainAgain ? "" : plainAgain.error().message));
  }
}

// Parses a condition expression; a parsed term is a well-formed flat tree and evaluates.
inline void checkCondition(std::string_view expression) {
  (void)model::parseDatafieldName(expression);
  auto term = model::parseConditionTerm(expression);
  if (!term) {
    if (term.error().offset > expression.size())
      violated("a condition error lies past the expression", expression);
    return;
  }
  if (term->nodes.empty()) violated("a parsed condition has no nodes", expression);
  // Nodes refer only backwards, to nodes and literals that exist.
  for (std::size_t i = 0; i < term->nodes.size(); ++i) {
    const model::ConditionTerm::Node& n = term->nodes[i];
    if (n.op == model::ConditionTerm::Op::Literal && n.literal >= term->literals.size()) {
      violated("a condition node names a literal that does not exist", expression);
    }
    for (std::uint32_t child : n.children) {
      if (child >= i) violated("a condition node refers forwards", expression);
    }
  }
  for (const model::Literal& lit : term->literals) {
    if (lit.args.size() != model::checkArity(lit.check))
      violated("a literal with the wrong arity parsed", expression);
    if (lit.offset >= expression.size()) violated("a literal lies past the expression", expression);
    (void)model::checkKindName(lit.check);
    (void)lit.field.str();
  }
  std::vector<bool> values(term->literals.size(), false);
  (void)term->evaluate(values);
  values.flip();
  (void)term->evaluate(values);
}

}  // namespace scc::fuzz
