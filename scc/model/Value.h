#pragma once
// A parameter value of any FORMAT.md type. The variant's alternative index equals the
// TypeKind, so a value knows its type without a separate tag.
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "scc/model/Type.h"

namespace scc::model {

struct Vector3 {
  float x = 0, y = 0, z = 0;
  friend bool operator==(const Vector3&, const Vector3&) = default;
};
struct Quaternion {
  float qw = 1, qx = 0, qy = 0, qz = 0;
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};
struct Pose {
  Vector3 position;
  Quaternion orientation;
  friend bool operator==(const Pose&, const Pose&) = default;
};
struct Frame {
  std::string frame;
  std::string agent;
  friend bool operator==(const Frame&, const Frame&) = default;
};
struct FramedPosition {
  Vector3 position;
  Frame frame;
  friend bool operator==(const FramedPosition&, const FramedPosition&) = default;
};
struct FramedDirection {
  Vector3 direction;
  Frame frame;
  friend bool operator==(const FramedDirection&, const FramedDirection&) = default;
};
struct FramedOrientation {
  Quaternion orientation;
  Frame frame;
  friend bool operator==(const FramedOrientation&, const FramedOrientation&) = default;
};
struct FramedPose {
  Pose pose;
  Frame frame;
  friend bool operator==(const FramedPose&, const FramedPose&) = default;
};
// Column-major, as Eigen stores it.
struct Matrix {
  std::int32_t rows = 0;
  std::int32_t cols = 0;
  std::vector<float> data;
  friend bool operator==(const Matrix&, const Matrix&) = default;
};
struct ChannelRef {
  std::string observer;
  std::string channel;
  friend bool operator==(const ChannelRef&, const ChannelRef&) = default;
};
struct DatafieldRef {
  std::string observer;
  std::string channel;
  std::string datafield;
  friend bool operator==(const DatafieldRef&, const DatafieldRef&) = default;
};

class Value;
struct ValueList {
  TypeKind element = TypeKind::Invalid;
  std::vector<Value> items;
  friend bool operator==(const ValueList&, const ValueList&);
};
struct ValueMap {
  TypeKind element = TypeKind::Invalid;
  std::map<std::string, Value> items;
  friend bool operator==(const ValueMap&, const ValueMap&);
};

class Value {
public:
  using Storage = std::variant<std::monostate, bool, std::int32_t, float, double, std::string, Vector3,
                               Quaternion, Pose, FramedPosition, FramedDirection, FramedOrientation,
                               FramedPose, Matrix, ChannelRef, DatafieldRef, ValueList, ValueMap>;

  Value() = default;
  template <typename T>
    requires std::is_constructible_v<Storage, T&&> && (!std::is_same_v<std::decay_t<T>, Value>)
  Value(T&& v) : data_(std::forward<T>(v)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool isSet() const { return data_.index() != 0; }
  [[nodiscard]] TypeKind kind() const { return static_cast<TypeKind>(data_.index()); }
  [[nodiscard]] Type type() const;
  [[nodiscard]] const Storage& storage() const { return data_; }
  [[nodiscard]] Storage& storage() { return data_; }

  template <typename T>
  [[nodiscard]] const T* get() const {
    return std::get_if<T>(&data_);
  }
  template <typename T>
  [[nodiscard]] T* get() {
    return std::get_if<T>(&data_);
  }

  // A short human-readable rendering for messages and `scc run` output.
  [[nodiscard]] std::string toDisplayString() const;

  // The default-constructed value of a type (0, "", empty list, identity pose, ...).
  static Value zero(const Type& type);

  friend bool operator==(const Value& a, const Value& b) { return a.data_ == b.data_; }

private:
  Storage data_;
};

static_assert(std::variant_size_v<Value::Storage> == static_cast<std::size_t>(TypeKind::Map) + 1,
              "Value alternatives must follow TypeKind");

}  // namespace scc::model
