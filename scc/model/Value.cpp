#include "scc/model/Value.h"

#include <cstdio>
#include <sstream>

namespace scc::model {
namespace {

std::string num(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", d);
  return buf;
}

std::string vec(const Vector3& v) {
  return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}
std::string quat(const Quaternion& q) {
  return "(qw " + num(q.qw) + ", qx " + num(q.qx) + ", qy " + num(q.qy) + ", qz " + num(q.qz) + ")";
}
std::string frame(const Frame& f) {
  return " frame " + f.frame + (f.agent.empty() ? "" : " agent " + f.agent);
}

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};

}  // namespace

bool operator==(const ValueList& a, const ValueList& b) {
  return a.element == b.element && a.items == b.items;
}
bool operator==(const ValueMap& a, const ValueMap& b) {
  return a.element == b.element && a.items == b.items;
}

Type Value::type() const {
  if (const auto* l = get<ValueList>()) return Type{TypeKind::List, l->element};
  if (const auto* m = get<ValueMap>()) return Type{TypeKind::Map, m->element};
  return Type::single(kind());
}

Value Value::zero(const Type& type) {
  switch (type.kind) {
    case TypeKind::Invalid:
      return {};
    case TypeKind::Bool:
      return false;
    case TypeKind::Int:
      return std::int32_t{0};
    case TypeKind::Float:
      return 0.0F;
    case TypeKind::Double:
      return 0.0;
    case TypeKind::String:
      return std::string();
    case TypeKind::Vector3:
      return Vector3{};
    case TypeKind::Quaternion:
      return Quaternion{};
    case TypeKind::Pose:
      return Pose{};
    case TypeKind::FramedPosition:
      return FramedPosition{};
    case TypeKind::FramedDirection:
      return FramedDirection{};
    case TypeKind::FramedOrientation:
      return FramedOrientation{};
    case TypeKind::FramedPose:
      return FramedPose{};
    case TypeKind::Matrix:
      return Matrix{};
    case TypeKind::ChannelRef:
      return ChannelRef{};
    case TypeKind::DatafieldRef:
      return DatafieldRef{};
    case TypeKind::List:
      return ValueList{type.element, {}};
    case TypeKind::Map:
      return ValueMap{type.element, {}};
  }
  return {};
}

std::string Value::toDisplayString() const {
  return std::visit(
      Overloaded{
          [](std::monostate) -> std::string { return "<unset>"; },
          [](bool b) -> std::string { return b ? "true" : "false"; },
          [](std::int32_t i) -> std::string { return std::to_string(i); },
          [](float f) -> std::string { return num(f); },
          [](double d) -> std::string { return num(d); },
          [](const std::string& s) -> std::string { return '"' + s + '"'; },
          [](const Vector3& v) -> std::string { return vec(v); },
          [](const Quaternion& q) -> std::string { return quat(q); },
          [](const Pose& p) -> std::string { return vec(p.position) + " " + quat(p.orientation); },
          [](const FramedPosition& p) -> std::string { return vec(p.position) + frame(p.frame); },
          [](const FramedDirection& p) -> std::string { return vec(p.direction) + frame(p.frame); },
          [](const FramedOrientation& p) -> std::string {
            return quat(p.orientation) + frame(p.frame);
          },
          [](const FramedPose& p) -> std::string {
            return vec(p.pose.position) + " " + quat(p.pose.orientation) + frame(p.frame);
          },
          [](const Matrix& m) -> std::string {
            return "Matrix " + std::to_string(m.rows) + "x" + std::to_string(m.cols);
          },
          [](const ChannelRef& c) -> std::string { return c.observer + "." + c.channel; },
          [](const DatafieldRef& d) -> std::string {
            return d.observer + "." + d.channel + "." + d.datafield;
          },
          [](const ValueList& l) -> std::string {
            std::string s = "[";
            for (std::size_t i = 0; i < l.items.size(); ++i)
              s += (i ? ", " : "") + l.items[i].toDisplayString();
            return s + "]";
          },
          [](const ValueMap& m) -> std::string {
            std::string s = "{";
            bool first = true;
            for (const auto& [k, v] : m.items) {
              s += (first ? "" : ", ") + k + ": " + v.toDisplayString();
              first = false;
            }
            return s + "}";
          },
      },
      data_);
}

}  // namespace scc::model
