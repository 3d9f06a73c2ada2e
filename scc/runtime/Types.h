#pragma once
// The C++ types of statechart parameters (scc-format(5), "Types and values"), as user code and the
// generated wrappers see them, and their conversion to and from model::Value.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "scc/model/Value.h"

namespace scc::runtime {

using Value = model::Value;

struct FramedPosition {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::string frame;
  std::string agent;
};
struct FramedDirection {
  Eigen::Vector3f direction = Eigen::Vector3f::Zero();
  std::string frame;
  std::string agent;
};
struct FramedOrientation {
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  std::string frame;
  std::string agent;
};
struct FramedPose {
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
  std::string frame;
  std::string agent;
};
using ChannelRef = model::ChannelRef;
using DatafieldRef = model::DatafieldRef;

// Thrown when a value does not have the type user code asked for; becomes Failure of the state.
class TypeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The TypeKind a C++ type maps to (for checks and messages).
template <typename T>
struct TypeOf;
template <>
struct TypeOf<bool> {
  static constexpr model::TypeKind kind = model::TypeKind::Bool;
};
template <>
struct TypeOf<int> {
  static constexpr model::TypeKind kind = model::TypeKind::Int;
};
template <>
struct TypeOf<float> {
  static constexpr model::TypeKind kind = model::TypeKind::Float;
};
template <>
struct TypeOf<double> {
  static constexpr model::TypeKind kind = model::TypeKind::Double;
};
template <>
struct TypeOf<std::string> {
  static constexpr model::TypeKind kind = model::TypeKind::String;
};
template <>
struct TypeOf<Eigen::Vector3f> {
  static constexpr model::TypeKind kind = model::TypeKind::Vector3;
};
template <>
struct TypeOf<Eigen::Quaternionf> {
  static constexpr model::TypeKind kind = model::TypeKind::Quaternion;
};
template <>
struct TypeOf<Eigen::Matrix4f> {
  static constexpr model::TypeKind kind = model::TypeKind::Pose;
};
template <>
struct TypeOf<FramedPosition> {
  static constexpr model::TypeKind kind = model::TypeKind::FramedPosition;
};
template <>
struct TypeOf<FramedDirection> {
  static constexpr model::TypeKind kind = model::TypeKind::FramedDirection;
};
template <>
struct TypeOf<FramedOrientation> {
  static constexpr model::TypeKind kind = model::TypeKind::FramedOrientation;
};
template <>
struct TypeOf<FramedPose> {
  static constexpr model::TypeKind kind = model::TypeKind::FramedPose;
};
template <>
struct TypeOf<Eigen::MatrixXf> {
  static constexpr model::TypeKind kind = model::TypeKind::Matrix;
};
template <>
struct TypeOf<ChannelRef> {
  static constexpr model::TypeKind kind = model::TypeKind::ChannelRef;
};
template <>
struct TypeOf<DatafieldRef> {
  static constexpr model::TypeKind kind = model::TypeKind::DatafieldRef;
};

// Single values.
Value toValue(bool v);
Value toValue(int v);
Value toValue(float v);
Value toValue(double v);
Value toValue(const std::string& v);
Value toValue(const char* v);
Value toValue(const Eigen::Vector3f& v);
Value toValue(const Eigen::Quaternionf& v);
Value toValue(const Eigen::Matrix4f& v);
Value toValue(const FramedPosition& v);
Value toValue(const FramedDirection& v);
Value toValue(const FramedOrientation& v);
Value toValue(const FramedPose& v);
Value toValue(const Eigen::MatrixXf& v);
Value toValue(const ChannelRef& v);
Value toValue(const DatafieldRef& v);

template <typename T>
Value toValue(const std::vector<T>& items) {
  model::ValueList list{TypeOf<T>::kind, {}};
  list.items.reserve(items.size());
  for (const T& item : items)
    list.items.push_back(toValue(item));
  return list;
}
template <typename T>
Value toValue(const std::map<std::string, T>& items) {
  model::ValueMap map{TypeOf<T>::kind, {}};
  for (const auto& [k, item] : items)
    map.items.emplace(k, toValue(item));
  return map;
}

// Reads a value as T; throws TypeError naming what it found.
void fromValue(const Value& v, bool& out);
void fromValue(const Value& v, int& out);
void fromValue(const Value& v, float& out);
void fromValue(const Value& v, double& out);
void fromValue(const Value& v, std::string& out);
void fromValue(const Value& v, Eigen::Vector3f& out);
void fromValue(const Value& v, Eigen::Quaternionf& out);
void fromValue(const Value& v, Eigen::Matrix4f& out);
void fromValue(const Value& v, FramedPosition& out);
void fromValue(const Value& v, FramedDirection& out);
void fromValue(const Value& v, FramedOrientation& out);
void fromValue(const Value& v, FramedPose& out);
void fromValue(const Value& v, Eigen::MatrixXf& out);
void fromValue(const Value& v, ChannelRef& out);
void fromValue(const Value& v, DatafieldRef& out);

[[noreturn]] void throwTypeError(const Value& v, model::TypeKind wanted);

template <typename T>
void fromValue(const Value& v, std::vector<T>& out) {
  const auto* list = v.get<model::ValueList>();
  if (list == nullptr) throwTypeError(v, model::TypeKind::List);
  out.clear();
  out.reserve(list->items.size());
  for (const Value& item : list->items) {
    T element{};  // not emplace_back(): std::vector<bool> has no bool& elements
    fromValue(item, element);
    out.push_back(std::move(element));
  }
}
template <typename T>
void fromValue(const Value& v, std::map<std::string, T>& out) {
  const auto* map = v.get<model::ValueMap>();
  if (map == nullptr) throwTypeError(v, model::TypeKind::Map);
  out.clear();
  for (const auto& [k, item] : map->items)
    fromValue(item, out[k]);
}

template <typename T>
T valueAs(const Value& v) {
  T out{};
  fromValue(v, out);
  return out;
}

}  // namespace scc::runtime
