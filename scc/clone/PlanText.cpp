#include "scc/clone/PlanText.h"

#include "scc/support/Text.h"

namespace scc::clone {

namespace {

std::string usedBy(const PlannedGroup& p) {
  return p.usedBy.empty() ? std::string("given") : "used by " + join(p.usedBy, ", ");
}

const ClonedGroup* cloneOf(const std::vector<ClonedGroup>& clones, const PlannedGroup& p) {
  for (const ClonedGroup& c : clones) {
    if (c.planned == &p) return &c;
  }
  return nullptr;
}

}  // namespace

std::string planText(const ClonePlan& plan, const std::vector<ClonedGroup>& clones,
                     bool withFiles) {
  std::string out = "scc clone --prefix " + plan.prefix + ": " +
                    std::to_string(plan.count(Action::Clone)) + " to clone, " +
                    std::to_string(plan.count(Action::Reuse)) + " to reuse, " +
                    std::to_string(plan.count(Action::Leave)) + " left as they are\n";
  for (const PlannedGroup& p : plan.groups) {
    switch (p.action) {
      case Action::Clone: {
        out += "  clone " + p.name + " -> " + p.newName + " (" + usedBy(p) + ")\n";
        const ClonedGroup* c = cloneOf(clones, p);
        if (c == nullptr) break;
        out += "        into " + c->dir.string() + "\n";
        if (!withFiles) break;
        for (const OutputFile& f : c->files)
          out += "        write " + f.path.lexically_relative(c->dir).string() + "\n";
        break;
      }
      case Action::Reuse:
        out += "  reuse " + p.name + " -> " + p.newName + " (" + usedBy(p) +
               "; exists: " + p.existing->file.string() + ")\n";
        break;
      case Action::Leave:
        out += "  leave " + p.name + " (" + usedBy(p) + "; " + p.reason + ")\n";
        break;
    }
  }
  return out;
}

}  // namespace scc::clone
