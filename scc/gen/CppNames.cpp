#include "scc/gen/CppNames.h"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace scc::gen {
namespace {

constexpr std::string_view kKeywords[] = {
    "alignas",       "alignof",     "and",
    "and_eq",        "asm",         "auto",
    "bitand",        "bitor",       "bool",
    "break",         "case",        "catch",
    "char",          "char8_t",     "char16_t",
    "char32_t",      "class",       "compl",
    "concept",       "const",       "consteval",
    "constexpr",     "constinit",   "const_cast",
    "continue",      "co_await",    "co_return",
    "co_yield",      "decltype",    "default",
    "delete",        "do",          "double",
    "dynamic_cast",  "else",        "enum",
    "explicit",      "export",      "extern",
    "false",         "float",       "for",
    "friend",        "goto",        "if",
    "inline",        "int",         "long",
    "mutable",       "namespace",   "new",
    "noexcept",      "not",         "not_eq",
    "nullptr",       "operator",    "or",
    "or_eq",         "private",     "protected",
    "public",        "register",    "reinterpret_cast",
    "requires",      "return",      "short",
    "signed",        "sizeof",      "static",
    "static_assert", "static_cast", "struct",
    "switch",        "template",    "this",
    "thread_local",  "throw",       "true",
    "try",           "typedef",     "typeid",
    "typename",      "union",       "unsigned",
    "using",         "virtual",     "void",
    "volatile",      "wchar_t",     "while",
    "xor",           "xor_eq",      "final",
    "override",
};

std::string single(model::TypeKind k) {
  using model::TypeKind;
  switch (k) {
    case TypeKind::Bool:
      return "bool";
    case TypeKind::Int:
      return "int";
    case TypeKind::Float:
      return "float";
    case TypeKind::Double:
      return "double";
    case TypeKind::String:
      return "std::string";
    case TypeKind::Vector3:
      return "Eigen::Vector3f";
    case TypeKind::Quaternion:
      return "Eigen::Quaternionf";
    case TypeKind::Pose:
      return "Eigen::Matrix4f";
    case TypeKind::FramedPosition:
      return "::scc::runtime::FramedPosition";
    case TypeKind::FramedDirection:
      return "::scc::runtime::FramedDirection";
    case TypeKind::FramedOrientation:
      return "::scc::runtime::FramedOrientation";
    case TypeKind::FramedPose:
      return "::scc::runtime::FramedPose";
    case TypeKind::Matrix:
      return "Eigen::MatrixXf";
    case TypeKind::ChannelRef:
      return "::scc::runtime::ChannelRef";
    case TypeKind::DatafieldRef:
      return "::scc::runtime::DatafieldRef";
    default:
      return "void";
  }
}

}  // namespace

bool isCppIdentifier(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) != 0) return false;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  if (name.size() >= 2 && name[0] == '_' &&
      (std::isupper(static_cast<unsigned char>(name[1])) != 0 || name[1] == '_')) {
    return false;  // reserved for the implementation
  }
  return std::find(std::begin(kKeywords), std::end(kKeywords), name) == std::end(kKeywords);
}

std::string cppType(const model::Type& type) {
  if (type.kind == model::TypeKind::List) return "std::vector<" + single(type.element) + ">";
  if (type.kind == model::TypeKind::Map)
    return "std::map<std::string, " + single(type.element) + ">";
  return single(type.kind);
}

}  // namespace scc::gen
