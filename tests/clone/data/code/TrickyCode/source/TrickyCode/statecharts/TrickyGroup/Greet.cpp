#include "Greet.h"

#include "TrickyGroupStatechartContext.generated.h"

namespace tg = TrickyGroup;

// Defined out of the namespace, qualified: TrickyGroup::Greet.
void TrickyGroup::Greet::onEnter() {
  using namespace TrickyGroup;
  std::string greeting = tg::TrickyGroupHelper::greeting(in.getname());
  // A macro that forms the name cannot be rewritten: scc clone warns and leaves it.
  std::string check = TRICKY_NAMESPACE::TrickyGroupHelper::motto();
  (void)check;
  (void)other::TrickyGroupHelper::where();
  out.setgreeting(greeting);
  out.setorigin(TrickyGroupHelper::origin());
  emit<Done>();
}
