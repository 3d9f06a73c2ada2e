// A check of the ArmarX JSON encoding of a value that builds nothing: the fast path in front of
// parseArmarXValue for the defaults of every parameter (ValueCodec.h).
//
// It accepts only what it can prove parseArmarXValue accepts, and answers "not known" (false)
// for everything else, which the caller then gives to parseArmarXValue (for the verdict and the
// message). To stay a strict subset of the decoder it is deliberately narrow:
//   - JSON as nlohmann-json reads it, except that strings must be printable ASCII without
//     escapes, no object the check interprets may repeat a key (the decoder would take the
//     last), nesting is at most kMaxDepth deep, there are at most kMaxNodes values and no byte
//     order mark;
//   - numbers only where their size is evident from the digits: ints of at most 9 digits
//     without fraction or exponent, floats and doubles whose integer digits plus exponent keep
//     them below 1e38 and 1e307;
//   - the single kinds bool, int, float, double, string, Vector3, Quaternion, Pose, the Framed*
//     kinds, ChannelRef and DatafieldRef, alone or in a List or Map (Matrix is left to the
//     decoder).
// tests/unit/ValueCheckTest.cpp cross-checks it against parseArmarXValue.
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "scc/json/ValueCodec.h"

namespace scc::json {
namespace {

using model::TypeKind;

constexpr std::string_view kSingle = "::armarx::SingleVariantBase";
constexpr std::string_view kList = "::armarx::SingleTypeVariantListBase";
constexpr std::string_view kMap = "::armarx::StringValueMapBase";
constexpr int kMaxDepth = 32;

enum class Kind : std::uint8_t { Object, Array, String, Number, True, False, Null };

// One JSON value of the text, in a flat tree: children are linked through `next`.
struct Node {
  Kind kind;
  bool integer;           // a number without fraction and exponent
  std::int32_t digits;    // a number's digits before the fraction ("0" counts 1)
  std::int32_t exponent;  // a number's exponent (0 if none)
  std::uint32_t begin;    // a string's content (no quotes), a number's token
  std::uint32_t size;
  std::uint32_t keyBegin;  // the key, if the value is an object member
  std::uint32_t keySize;
  std::int32_t firstChild;  // -1: none
  std::int32_t next;        // the next element or member of the parent; -1: the last
};

constexpr int kMaxNodes = 512;

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// The whole text parsed once into nodes; false (not known) on anything it does not take.
class Tree {
 public:
  explicit Tree(std::string_view text) : s_(text) {}

  bool parse() {
    space();
    if (value(0) != 0) return false;
    space();
    return i_ == s_.size();
  }

  [[nodiscard]] const Node& node(int n) const { return nodes_[static_cast<std::size_t>(n)]; }
  [[nodiscard]] std::string_view text(std::uint32_t begin, std::uint32_t size) const {
    return s_.substr(begin, size);
  }
  [[nodiscard]] std::string_view key(const Node& n) const { return text(n.keyBegin, n.keySize); }
  [[nodiscard]] std::string_view string(const Node& n) const { return text(n.begin, n.size); }

  // The member `key` of object node `n`, or -1.
  [[nodiscard]] int member(int n, std::string_view key) const {
    for (int c = node(n).firstChild; c >= 0; c = node(c).next) {
      if (this->key(node(c)) == key) return c;
    }
    return -1;
  }
  // True if no key of object node `n` repeats (the decoder would take the last one).
  [[nodiscard]] bool uniqueKeys(int n) const {
    for (int c = node(n).firstChild; c >= 0; c = node(c).next) {
      for (int d = node(n).firstChild; d != c; d = node(d).next) {
        if (key(node(c)) == key(node(d))) return false;
      }
    }
    return true;
  }

 private:
  void space() {
    while (i_ < s_.size() && isSpace(s_[i_]))
      ++i_;
  }
  bool take(char c) {
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }

  // A string of printable ASCII without escapes, at the position; its content.
  bool string(std::uint32_t& begin, std::uint32_t& size) {
    if (!take('"')) return false;
    std::size_t start = i_;
    while (i_ < s_.size()) {
      auto c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        begin = static_cast<std::uint32_t>(start);
        size = static_cast<std::uint32_t>(i_ - start);
        ++i_;
        return true;
      }
      if (c == '\\' || c < 0x20 || c >= 0x7f) return false;
      ++i_;
    }
    return false;
  }

  // The JSON number grammar (as nlohmann-json reads it); size facts in `n`.
  bool number(Node& n) {
    std::size_t start = i_;
    take('-');
    if (i_ >= s_.size()) return false;
    if (s_[i_] == '0') {
      ++i_;
      n.digits = 1;
    } else if (isDigit(s_[i_])) {
      while (i_ < s_.size() && isDigit(s_[i_])) {
        ++i_;
        ++n.digits;
      }
    } else {
      return false;
    }
    if (take('.')) {
      n.integer = false;
      if (i_ >= s_.size() || !isDigit(s_[i_])) return false;
      while (i_ < s_.size() && isDigit(s_[i_]))
        ++i_;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      n.integer = false;
      ++i_;
      bool negative = false;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) negative = s_[i_++] == '-';
      if (i_ >= s_.size() || !isDigit(s_[i_])) return false;
      int count = 0;
      std::int32_t e = 0;
      while (i_ < s_.size() && isDigit(s_[i_])) {
        if (++count > 4) return false;  // not known: huge exponents are left to the decoder
        e = e * 10 + (s_[i_++] - '0');
      }
      n.exponent = negative ? -e : e;
    }
    n.begin = static_cast<std::uint32_t>(start);
    n.size = static_cast<std::uint32_t>(i_ - start);
    return true;
  }

  // Parses one value into a new node; its index, or -1.
  int value(int depth) {
    if (depth > kMaxDepth || i_ >= s_.size() || count_ == kMaxNodes) return -1;
    int index = count_++;
    Node n{};
    n.integer = true;
    n.firstChild = -1;
    n.next = -1;
    char c = s_[i_];
    if (c == '{' || c == '[') {
      bool object = c == '{';
      n.kind = object ? Kind::Object : Kind::Array;
      ++i_;
      space();
      if (!take(object ? '}' : ']')) {
        int last = -1;
        for (;;) {
          space();
          std::uint32_t keyBegin = 0;
          std::uint32_t keySize = 0;
          if (object) {
            if (!string(keyBegin, keySize)) return -1;
            space();
            if (!take(':')) return -1;
            space();
          }
          int child = value(depth + 1);
          if (child < 0) return -1;
          nodes_[static_cast<std::size_t>(child)].keyBegin = keyBegin;
          nodes_[static_cast<std::size_t>(child)].keySize = keySize;
          if (last < 0) {
            n.firstChild = child;
          } else {
            nodes_[static_cast<std::size_t>(last)].next = child;
          }
          last = child;
          space();
          if (take(object ? '}' : ']')) break;
          if (!take(',')) return -1;
        }
      }
    } else if (c == '"') {
      n.kind = Kind::String;
      if (!string(n.begin, n.size)) return -1;
    } else if (c == '-' || isDigit(c)) {
      n.kind = Kind::Number;
      if (!number(n)) return -1;
    } else if (literal("true")) {
      n.kind = Kind::True;
    } else if (literal("false")) {
      n.kind = Kind::False;
    } else if (literal("null")) {
      n.kind = Kind::Null;
    } else {
      return -1;
    }
    nodes_[static_cast<std::size_t>(index)] = n;
    return index;
  }

  std::string_view s_;
  std::size_t i_ = 0;
  int count_ = 0;
  std::array<Node, kMaxNodes> nodes_;  // uninitialised until parsed
};

class Shapes {
 public:
  explicit Shapes(const Tree& tree) : t_(tree) {}

  [[nodiscard]] bool is(int n, Kind kind) const { return n >= 0 && t_.node(n).kind == kind; }
  // An object without repeated keys.
  [[nodiscard]] bool object(int n) const { return is(n, Kind::Object) && t_.uniqueKeys(n); }
  // A float whose digits keep it below 1e38 (the decoder's limit is just above 3.4e38).
  [[nodiscard]] bool isFloat(int n) const {
    return is(n, Kind::Number) && t_.node(n).digits + t_.node(n).exponent <= 38;
  }
  [[nodiscard]] bool isDouble(int n) const {
    return is(n, Kind::Number) && t_.node(n).digits + t_.node(n).exponent <= 307;
  }
  [[nodiscard]] bool isInt(int n) const {
    return is(n, Kind::Number) && t_.node(n).integer && t_.node(n).digits <= 9;
  }
  [[nodiscard]] bool stringIs(int n, std::string_view expected) const {
    return is(n, Kind::String) && t_.string(t_.node(n)) == expected;
  }

  [[nodiscard]] bool floats(int obj, std::initializer_list<std::string_view> keys) const {
    for (std::string_view k : keys) {
      if (!isFloat(t_.member(obj, k))) return false;
    }
    return true;
  }
  [[nodiscard]] bool strings(int obj, std::initializer_list<std::string_view> keys) const {
    for (std::string_view k : keys) {
      if (!is(t_.member(obj, k), Kind::String)) return false;
    }
    return true;
  }
  [[nodiscard]] bool frame(int obj) const {
    int agent = t_.member(obj, "agent");
    return is(t_.member(obj, "frame"), Kind::String) && (agent < 0 || is(agent, Kind::String));
  }

  // The "value" of a single variant of `kind`.
  [[nodiscard]] bool singleValue(int v, TypeKind kind) const {
    switch (kind) {
      case TypeKind::Bool:
        return is(v, Kind::True) || is(v, Kind::False);
      case TypeKind::Int:
        return isInt(v);
      case TypeKind::Float:
        return isFloat(v);
      case TypeKind::Double:
        return isDouble(v);
      case TypeKind::String:
        return is(v, Kind::String);
      default:
        break;
    }
    if (!object(v)) return false;
    switch (kind) {
      case TypeKind::Vector3:
        return floats(v, {"x", "y", "z"});
      case TypeKind::Quaternion:
        return floats(v, {"qw", "qx", "qy", "qz"});
      case TypeKind::Pose:
        return floats(v, {"x", "y", "z", "qw", "qx", "qy", "qz"});
      case TypeKind::FramedPosition:
      case TypeKind::FramedDirection:
        return floats(v, {"x", "y", "z"}) && frame(v);
      case TypeKind::FramedOrientation:
        return floats(v, {"qw", "qx", "qy", "qz"}) && frame(v);
      case TypeKind::FramedPose:
        return floats(v, {"x", "y", "z", "qw", "qx", "qy", "qz"}) && frame(v);
      case TypeKind::ChannelRef:
        return strings(v, {"observerName", "channelName"});
      case TypeKind::DatafieldRef:
        return strings(v, {"observerName", "channelName", "datafieldName"});
      default:
        return false;  // Matrix and anything new: the decoder decides
    }
  }

  // {"type":"::armarx::SingleVariantBase","variant":{"typeName":"<id>","value":<v>}}
  [[nodiscard]] bool armarxSingle(int n, TypeKind kind) const {
    if (!object(n) || !stringIs(t_.member(n, "type"), kSingle)) return false;
    int variant = t_.member(n, "variant");
    if (!object(variant)) return false;
    int typeName = t_.member(variant, "typeName");
    if (!is(typeName, Kind::String)) return false;
    auto found = model::singleKindOf(t_.string(t_.node(typeName)));
    return found && *found == kind && singleValue(t_.member(variant, "value"), kind);
  }

  [[nodiscard]] bool value(const model::Type& type) const {
    constexpr int kRoot = 0;
    if (type.kind == TypeKind::List) {
      if (!object(kRoot) || !stringIs(t_.member(kRoot, "type"), kList)) return false;
      int array = t_.member(kRoot, "array");
      if (!is(array, Kind::Array)) return false;
      for (int item = t_.node(array).firstChild; item >= 0; item = t_.node(item).next) {
        if (!armarxSingle(item, type.element)) return false;
      }
      return true;
    }
    if (type.kind == TypeKind::Map) {
      if (!object(kRoot) || !stringIs(t_.member(kRoot, "type"), kMap)) return false;
      int map = t_.member(kRoot, "map");
      if (!object(map)) return false;
      for (int item = t_.node(map).firstChild; item >= 0; item = t_.node(item).next) {
        if (!armarxSingle(item, type.element)) return false;
      }
      return true;
    }
    return armarxSingle(kRoot, type.kind);
  }

 private:
  const Tree& t_;
};

}  // namespace

bool knownValidArmarXValue(std::string_view json, const model::Type& type) {
  if (!type.valid() || json.size() > 0xffffffU) return false;
  Tree tree(json);
  return tree.parse() && Shapes(tree).value(type);
}

}  // namespace scc::json
