#include "scc/model/StateSignature.h"

namespace scc::model {
namespace {

void addParameters(std::string& out, const char* label, const std::vector<Parameter>& params) {
  out += label;
  out += ':';
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i != 0) out += ',';
    Type t = params[i].parsedType();
    out += params[i].name + ":" + (t.valid() ? t.docName() : params[i].type);
  }
  out += '|';
}

}  // namespace

std::string stateSignature(const State& state) {
  std::string out;
  addParameters(out, "in", state.inputs);
  addParameters(out, "out", state.outputs);
  addParameters(out, "local", state.locals);
  out += "ev:";
  std::vector<std::string> events = state.raisableEvents();
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (i != 0) out += ',';
    out += events[i];
  }
  return out;
}

}  // namespace scc::model
