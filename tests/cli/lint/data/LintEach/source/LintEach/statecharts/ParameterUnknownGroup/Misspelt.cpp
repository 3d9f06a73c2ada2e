#include "Misspelt.h"

namespace ParameterUnknownGroup {

void Misspelt::onEnter() {
  int count = getInput<int>("cuont");
  setLocal("twcie", count);
  setOutput("answer", count);
  out.setresult(in.getcount());
  emit<Done>();
}

}  // namespace ParameterUnknownGroup
