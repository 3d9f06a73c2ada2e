// scc's ext elements: Conditions and Timeout (SCC150[3-57]).
#include <algorithm>
#include <cctype>
#include <charconv>

#include "scc/check/CheckContext.h"
#include "scc/model/ConditionExpression.h"
#include "scc/support/Text.h"

namespace scc::check {
namespace {

bool declares(const model::State& state, std::string_view event) {
  auto events = state.raisableEvents();
  return std::find(events.begin(), events.end(), event) != events.end();
}

void reportUndeclared(CheckContext& ctx, const model::State& state, SourceLoc at,
                      std::string_view what, const std::string& event) {
  ctx.report(Rule::ConditionEventUnknown, at,
             std::string(what) + " fires event '" + event + "', which state '" + state.name +
                 "' does not declare" + didYouMean(event, state.raisableEvents()))
      .note(state.loc, "declare it in <Events> so that the parent can connect it");
}

// Where `$name` is written in the literal (the parser keeps only the literal's offset), so the
// caret points at the parameter rather than at the observer name before it.
std::size_t argumentOffset(const model::Condition& c, const model::Literal& lit,
                           const model::LiteralArgument& arg) {
  std::string_view text = c.expression;
  std::string needle = "$" + arg.text;
  for (std::size_t at = text.find(needle, lit.offset); at != std::string_view::npos;
       at = text.find(needle, at + 1)) {
    std::size_t after = at + needle.size();
    bool wholeName =
        after == text.size() || !(std::isalnum(static_cast<unsigned char>(text[after])) != 0 ||
                                  text[after] == '_' || text[after] == '-' || text[after] == ':');
    if (wholeName) return at;
  }
  return lit.offset;
}

}  // namespace

void checkExtensions(CheckContext& ctx, const StateUnderCheck& s) {
  const model::State& state = s.state;
  for (const model::Condition& c : state.conditions) {
    if (!declares(state, c.event))
      reportUndeclared(ctx, state, ctx.attr(c.loc, "event"), "a condition", c.event);
    auto term = model::parseConditionTerm(c.expression);
    if (!term) {
      ctx.report(Rule::ConditionMalformed, ctx.attrOffset(c.loc, "expression", term.error().offset),
                 "condition expression does not parse: " + term.error().message);
      continue;
    }
    for (const model::Literal& lit : term->literals) {
      for (const model::LiteralArgument& arg : lit.args) {
        if (arg.kind != model::LiteralArgument::Kind::Parameter) continue;
        bool known = state.findParameter(model::ParameterKind::Input, arg.text) != nullptr ||
                     state.findParameter(model::ParameterKind::Local, arg.text) != nullptr;
        if (!known) {
          ctx.report(Rule::ConditionParameterUnknown,
                     ctx.attrOffset(c.loc, "expression", argumentOffset(c, lit, arg)),
                     "condition refers to '$" + arg.text +
                         "', which is no input or local parameter of '" + state.name + "'");
        }
      }
    }
  }
  if (state.timeout) {
    const model::Timeout& t = *state.timeout;
    if (!declares(state, t.event))
      reportUndeclared(ctx, state, ctx.attr(t.loc, "event"), "the timeout", t.event);
    long long ms = 0;
    auto [ptr, ec] = std::from_chars(t.ms.data(), t.ms.data() + t.ms.size(), ms);
    if (ec != std::errc() || ptr != t.ms.data() + t.ms.size() || ms <= 0) {
      ctx.report(Rule::TimeoutInvalid, ctx.attr(t.loc, "ms"),
                 "timeout ms='" + t.ms + "' is not a positive whole number of milliseconds");
    }
  }
}

}  // namespace scc::check
