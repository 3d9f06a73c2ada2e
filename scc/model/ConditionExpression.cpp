#include "scc/model/ConditionExpression.h"

#include <array>
#include <cctype>
#include <charconv>

namespace scc::model {
namespace {

struct CheckInfo {
  CheckKind kind;
  std::string_view name;
  std::size_t arity;
};

constexpr std::array kChecks = {
    CheckInfo{CheckKind::Equals, "equals", 1},
    CheckInfo{CheckKind::Larger, "larger", 1},
    CheckInfo{CheckKind::Smaller, "smaller", 1},
    CheckInfo{CheckKind::InRange, "inrange", 2},
    CheckInfo{CheckKind::Approx, "approx", 2},
    CheckInfo{CheckKind::MagnitudeLarger, "magnitudeLarger", 1},
    CheckInfo{CheckKind::MagnitudeSmaller, "magnitudeSmaller", 1},
    CheckInfo{CheckKind::PoseDistance, "poseDistance", 2},
    CheckInfo{CheckKind::Updated, "updated", 0},
    CheckInfo{CheckKind::Changed, "changed", 0},
    CheckInfo{CheckKind::Valid, "valid", 0},
};

struct ParseError {
  std::string message;
  std::size_t offset;
};

// Deeper nesting of '(' and '!' is refused: the parser recurses once per level, and an
// expression comes from an XML attribute that may be megabytes long.
constexpr std::size_t kMaxDepth = 256;

bool isIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == ':';
}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  ConditionTerm parse() {
    skipSpace();
    if (pos_ == text_.size()) fail("the condition is empty");
    parseOr();
    skipSpace();
    if (pos_ != text_.size())
      fail("unexpected '" + std::string(1, text_[pos_]) + "'; expected '&&', '||' or the end");
    return std::move(term_);
  }

  // Name segments separated by '.', for a datafield.
  std::vector<std::string> parseSegments() {
    std::vector<std::string> segments;
    segments.push_back(parseSegment());
    while (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      segments.push_back(parseSegment());
    }
    return segments;
  }

  [[nodiscard]] bool atEnd() const { return pos_ == text_.size(); }

 private:
  [[noreturn]] void fail(std::string message) { throw ParseError{std::move(message), pos_}; }

  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])) != 0)
      ++pos_;
  }

  bool consume(std::string_view token) {
    skipSpace();
    if (text_.substr(pos_, token.size()) == token) {
      pos_ += token.size();
      return true;
    }
    return false;
  }

  std::uint32_t addNode(ConditionTerm::Node node) {
    term_.nodes.push_back(std::move(node));
    return static_cast<std::uint32_t>(term_.nodes.size() - 1);
  }

  std::uint32_t parseOr() {
    std::vector<std::uint32_t> parts{parseAnd()};
    while (consume("||"))
      parts.push_back(parseAnd());
    if (parts.size() == 1) return parts.front();
    return addNode({ConditionTerm::Op::Or, 0, std::move(parts)});
  }

  std::uint32_t parseAnd() {
    std::vector<std::uint32_t> parts{parseUnary()};
    while (consume("&&"))
      parts.push_back(parseUnary());
    if (parts.size() == 1) return parts.front();
    return addNode({ConditionTerm::Op::And, 0, std::move(parts)});
  }

  std::uint32_t parseUnary() {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == '!' && text_.substr(pos_, 2) != "!=") {
      enter();
      ++pos_;
      std::uint32_t inner = parseUnary();
      --depth_;
      return addNode({ConditionTerm::Op::Not, 0, {inner}});
    }
    if (pos_ < text_.size() && text_[pos_] == '(') {
      enter();
      ++pos_;
      std::uint32_t inner = parseOr();
      if (!consume(")")) fail("expected ')'");
      --depth_;
      return inner;
    }
    return parseLiteral();
  }

  void enter() {
    if (++depth_ > kMaxDepth)
      fail("the condition is nested too deeply (more than " + std::to_string(kMaxDepth) +
           " levels of '(' and '!')");
  }

  std::string parseSegment() {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == '"') {
      std::size_t end = text_.find('"', pos_ + 1);
      if (end == std::string_view::npos) fail("unterminated quoted name");
      if (end == pos_ + 1) fail("empty quoted name");
      std::string s(text_.substr(pos_ + 1, end - pos_ - 1));
      pos_ = end + 1;
      return s;
    }
    std::size_t start = pos_;
    while (pos_ < text_.size() && isIdentChar(text_[pos_]))
      ++pos_;
    if (start == pos_)
      fail(pos_ < text_.size() ? "expected a name, found '" + std::string(1, text_[pos_]) + "'"
                               : "expected a name");
    return std::string(text_.substr(start, pos_ - start));
  }

  std::uint32_t parseLiteral() {
    skipSpace();
    Literal lit;
    lit.offset = pos_;
    std::vector<std::string> segments = parseSegments();
    if (segments.size() != 3) {
      pos_ = lit.offset;
      fail(
          "a literal starts with Observer.channel.datafield (three names separated by '.'), "
          "found " +
          std::to_string(segments.size()) + (segments.size() == 1 ? " name" : " names"));
    }
    lit.field = {segments[0], segments[1], segments[2]};
    skipSpace();
    std::size_t checkAt = pos_;
    std::string check = parseSegment();
    auto kind = parseCheckKind(check);
    if (!kind) {
      pos_ = checkAt;
      std::string known;
      for (const CheckInfo& c : kChecks)
        known += (known.empty() ? "" : ", ") + std::string(c.name);
      fail("unknown check '" + check + "'; the checks are " + known);
    }
    lit.check = *kind;
    if (!consume("(")) fail("expected '(' after '" + check + "'");
    skipSpace();
    if (!consume(")")) {
      do {
        lit.args.push_back(parseArgument());
      } while (consume(","));
      if (!consume(")")) fail("expected ',' or ')'");
    }
    if (lit.args.size() != checkArity(lit.check)) {
      pos_ = checkAt;
      fail("'" + check + "' takes " + std::to_string(checkArity(lit.check)) + " argument" +
           (checkArity(lit.check) == 1 ? "" : "s") + ", found " + std::to_string(lit.args.size()));
    }
    term_.literals.push_back(std::move(lit));
    return addNode(
        {ConditionTerm::Op::Literal, static_cast<std::uint32_t>(term_.literals.size() - 1), {}});
  }

  LiteralArgument parseArgument() {
    skipSpace();
    LiteralArgument arg;
    if (pos_ >= text_.size()) fail("expected an argument");
    char c = text_[pos_];
    if (c == '$') {
      ++pos_;
      std::size_t start = pos_;
      while (pos_ < text_.size() && isIdentChar(text_[pos_]))
        ++pos_;
      if (start == pos_) fail("expected a parameter name after '$'");
      arg.kind = LiteralArgument::Kind::Parameter;
      arg.text = std::string(text_.substr(start, pos_ - start));
      return arg;
    }
    if (c == '"') {
      std::size_t end = text_.find('"', pos_ + 1);
      if (end == std::string_view::npos) fail("unterminated string");
      arg.kind = LiteralArgument::Kind::String;
      arg.text = std::string(text_.substr(pos_ + 1, end - pos_ - 1));
      pos_ = end + 1;
      return arg;
    }
    if (text_.substr(pos_, 4) == "true" || text_.substr(pos_, 5) == "false") {
      arg.kind = LiteralArgument::Kind::Bool;
      arg.boolean = text_[pos_] == 't';
      pos_ += arg.boolean ? 4 : 5;
      return arg;
    }
    const char* begin = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    if (*begin == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, end, arg.number);
    if (ec != std::errc()) fail("expected a number, a \"string\", true, false or a $parameter");
    pos_ = static_cast<std::size_t>(ptr - text_.data());
    return arg;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
  ConditionTerm term_;
};

bool evaluateNode(const ConditionTerm& term, std::uint32_t index, const std::vector<bool>& values) {
  const ConditionTerm::Node& n = term.nodes[index];
  switch (n.op) {
    case ConditionTerm::Op::Literal:
      return values[n.literal];
    case ConditionTerm::Op::Not:
      return !evaluateNode(term, n.children[0], values);
    case ConditionTerm::Op::And:
      for (std::uint32_t c : n.children) {
        if (!evaluateNode(term, c, values)) return false;
      }
      return true;
    case ConditionTerm::Op::Or:
      for (std::uint32_t c : n.children) {
        if (evaluateNode(term, c, values)) return true;
      }
      return false;
  }
  return false;
}

}  // namespace

std::optional<CheckKind> parseCheckKind(std::string_view name) {
  for (const CheckInfo& c : kChecks) {
    if (c.name == name) return c.kind;
  }
  return std::nullopt;
}

std::string_view checkKindName(CheckKind kind) {
  return kChecks[static_cast<std::size_t>(kind)].name;
}

std::size_t checkArity(CheckKind kind) {
  return kChecks[static_cast<std::size_t>(kind)].arity;
}

bool ConditionTerm::evaluate(const std::vector<bool>& literalValues) const {
  return !nodes.empty() && evaluateNode(*this, root(), literalValues);
}

Expected<ConditionTerm> parseConditionTerm(std::string_view text) {
  try {
    return Parser(text).parse();
  } catch (const ParseError& e) {
    return Error{e.message, e.offset};
  }
}

std::optional<DatafieldName> parseDatafieldName(std::string_view text) {
  try {
    Parser p(text);
    std::vector<std::string> segments = p.parseSegments();
    if (!p.atEnd() || segments.size() != 3) return std::nullopt;
    return DatafieldName{segments[0], segments[1], segments[2]};
  } catch (const ParseError&) {
    return std::nullopt;
  }
}

}  // namespace scc::model
