#pragma once
// Conditions built in user code (paper Box 1): literals on observer datafields combined with
// && || !, installed with installConditionFor<E>(term) from the generated wrappers. A term is
// the same Boolean term as the ext <Conditions> element; it is rendered to that syntax and
// parsed by the same parser, so both ways behave alike.
#include <string>
#include <variant>
#include <vector>

namespace scc::runtime {

class Term {
 public:
  using Argument = std::variant<double, std::string, bool>;

  // Observer.channel.datafield check(args), e.g.
  //   Term::literal("ForceTorqueObserver", "forces", "TCP R", "magnitudeLarger", {5.0})
  static Term literal(const std::string& observer, const std::string& channel,
                      const std::string& datafield, const std::string& check,
                      const std::vector<Argument>& args = {});

  friend Term operator&&(const Term& a, const Term& b) {
    return Term("(" + a.text_ + ") && (" + b.text_ + ")");
  }
  friend Term operator||(const Term& a, const Term& b) {
    return Term("(" + a.text_ + ") || (" + b.text_ + ")");
  }
  friend Term operator!(const Term& a) { return Term("!(" + a.text_ + ")"); }

  // The term in the syntax of <Condition expression="...">.
  [[nodiscard]] const std::string& expression() const { return text_; }

 private:
  explicit Term(std::string text) : text_(std::move(text)) {}
  std::string text_;
};

// Box 1 spelling: Literal(DataFieldIdentifier, "larger", {0.5}).
inline Term Literal(const std::string& observer, const std::string& channel,
                    const std::string& datafield, const std::string& check,
                    const std::vector<Term::Argument>& args = {}) {
  return Term::literal(observer, channel, datafield, check, args);
}

}  // namespace scc::runtime
