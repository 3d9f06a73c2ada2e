#include "scc/runtime/Condition.h"

#include <sstream>

namespace scc::runtime {
namespace {

std::string segment(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == ':'))
      plain = false;
  }
  return plain ? s : "\"" + s + "\"";
}

}  // namespace

Term Term::literal(const std::string& observer, const std::string& channel,
                   const std::string& datafield, const std::string& check,
                   const std::vector<Argument>& args) {
  std::ostringstream out;
  out.precision(17);
  out << segment(observer) << '.' << segment(channel) << '.' << segment(datafield) << ' ' << check
      << '(';
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i != 0) out << ", ";
    if (const auto* d = std::get_if<double>(&args[i])) out << *d;
    if (const auto* s = std::get_if<std::string>(&args[i])) out << '"' << *s << '"';
    if (const auto* b = std::get_if<bool>(&args[i])) out << (*b ? "true" : "false");
  }
  out << ')';
  return Term(out.str());
}

}  // namespace scc::runtime
