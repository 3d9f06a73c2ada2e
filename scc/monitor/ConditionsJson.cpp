#include "scc/monitor/ConditionsJson.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "scc/json/ValueCodec.h"

namespace scc::monitor {
namespace {

using Term = model::ConditionTerm;
using View = runtime::LocalConditionHandler::ConditionView;

// The shortest text that reads back as `v`; a float widened to double (a joint's target less
// its tolerance, in user code) as the float's: -0.59, not -0.5899999737739563.
std::string numberText(double v) {
  char text[32];
  auto f = static_cast<float>(v);
  auto [end, ec] = std::isfinite(v) && static_cast<double>(f) == v
                       ? std::to_chars(text, text + sizeof text, f)
                       : std::to_chars(text, text + sizeof text, v);
  return ec == std::errc() ? std::string(text, end) : std::to_string(v);
}

// An argument as written, a $parameter with the value it was installed with.
std::string argumentText(const model::LiteralArgument& a, const model::Value* installed) {
  switch (a.kind) {
    case model::LiteralArgument::Kind::Number:
      return numberText(a.number);
    case model::LiteralArgument::Kind::String:
      return nlohmann::json(a.text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    case model::LiteralArgument::Kind::Bool:
      return a.boolean ? "true" : "false";
    case model::LiteralArgument::Kind::Parameter:
      return "$" + a.text +
             (installed != nullptr ? " = " + json::encodePlainValue(*installed) : "");
  }
  return {};
}

const char* opName(Term::Op op) {
  switch (op) {
    case Term::Op::Literal:
      return "literal";
    case Term::Op::And:
      return "and";
    case Term::Op::Or:
      return "or";
    case Term::Op::Not:
      return "not";
  }
  return "literal";
}

// The node and its value, evaluated as ConditionTerm::evaluate does.
nlohmann::json node(const View& v, std::uint32_t index, bool& value) {
  const runtime::LocalConditionHandler::ConditionShape& shape = *v.shape;
  const Term::Node& n = shape.term.nodes.at(index);
  nlohmann::json j{{"op", opName(n.op)}};
  if (n.op == Term::Op::Literal) {
    const model::Literal& lit = shape.term.literals.at(n.literal);
    value = n.literal < v.truths.size() && v.truths[n.literal];
    nlohmann::json args = nlohmann::json::array();
    for (std::size_t k = 0; k < lit.args.size(); ++k) {
      const model::Value* installed = nullptr;
      if (n.literal < shape.args.size() && k < shape.args[n.literal].size())
        installed = &shape.args[n.literal][k];
      args.push_back(argumentText(lit.args[k], installed));
    }
    j["datafield"] = lit.field.str();
    j["check"] = std::string(model::checkKindName(lit.check));
    j["args"] = std::move(args);
  } else {
    nlohmann::json children = nlohmann::json::array();
    bool any = false;
    bool all = true;
    for (std::uint32_t c : n.children) {
      bool cv = false;
      children.push_back(node(v, c, cv));
      any = any || cv;
      all = all && cv;
    }
    value = n.op == Term::Op::And ? all : n.op == Term::Op::Or ? any : !all;  // Not: one child
    j["children"] = std::move(children);
  }
  j["value"] = value;
  return j;
}

nlohmann::json condition(const View& v) {
  nlohmann::json j{{"id", v.id},
                   {"state", v.shape->state},
                   {"expression", v.shape->expression},
                   {"value", v.value},
                   {"fired", v.fired}};
  if (v.firedAt >= 0) j["firedAfter"] = std::round((v.firedAt - v.installedAt) * 1000) / 1000;
  if (!v.shape->term.nodes.empty()) {
    bool value = false;
    j["term"] = node(v, v.shape->term.root(), value);
  }
  return j;
}

}  // namespace

std::string conditionsJson(const runtime::LocalConditionHandler::ConditionsView& view,
                           double keepRemoved, std::size_t limit) {
  nlohmann::json installed = nlohmann::json::array();
  for (const View& v : view.installed) {
    if (installed.size() == limit) break;
    if (v.shape) installed.push_back(condition(v));
  }
  nlohmann::json removed = nlohmann::json::array();
  for (const View& v : view.removed) {
    if (v.shape && v.removedAt >= 0 && view.now - v.removedAt <= keepRemoved)
      removed.push_back(condition(v));
  }
  nlohmann::json j{{"installed", std::move(installed)}, {"removed", std::move(removed)}};
  if (view.installed.size() > limit) j["more"] = view.installed.size() - limit;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace scc::monitor
