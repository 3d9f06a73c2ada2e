#pragma once
// A parameter value of any type of scc-format(5). The variant's alternative index equals the
// TypeKind, so a value knows its type without a separate tag.
#include <cstdint>
#include <map>
#include <memory>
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
  using Storage =
      std::variant<std::monostate, bool, std::int32_t, float, double, std::string, Vector3,
                   Quaternion, Pose, FramedPosition, FramedDirection, FramedOrientation, FramedPose,
                   Matrix, ChannelRef, DatafieldRef, ValueList, ValueMap>;

  Value() = default;
  template <typename T>
    requires std::is_constructible_v<Storage, T&&> && (!std::is_same_v<std::decay_t<T>, Value>)
  Value(T&& v) : data_(std::forward<T>(v)) {}  // NOLINT(google-explicit-constructor)
  Value(const Value&) = default;
  Value(Value&&) noexcept = default;
  Value& operator=(Value&&) noexcept = default;
  ~Value() = default;

  // The runtime copies parameters on every transition: values of the plain kinds (numbers,
  // vectors, poses) own nothing, so they are copied without std::variant's visitation.
  Value& operator=(const Value& other) {
    if (this != &other && isPlain(kind()) && isPlain(other.kind())) {
      copyPlain(other);
    } else {
      assignOther(other);
    }
    return *this;
  }
  // operator=, always inlined: for the runtime's parameter copies, where the call costs as much
  // as copying a plain value.
  [[gnu::always_inline]] void assign(const Value& other) {
    if (this == &other) return;
    if (isPlain(kind()) && isPlain(other.kind())) {
      copyPlain(other);
    } else {
      assignOther(other);
    }
  }
  // assign() into a value known to be unset (nothing to destroy, not `other`).
  [[gnu::always_inline]] void assignToUnset(const Value& other) {
    if (isPlain(other.kind())) {
      copyPlain(other);
    } else {
      assignOther(other);
    }
  }
  // Unsets the value (cheaply for the plain kinds).
  [[gnu::always_inline]] void reset() {
    if (isPlain(kind())) {
      std::construct_at(&data_, std::in_place_index<0>);  // nothing to destroy: reuse the storage
    } else {
      data_.emplace<std::monostate>();
    }
  }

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
  // Kinds whose alternative is trivially destructible and copyable.
  static constexpr bool isPlain(TypeKind k) {
    return k <= TypeKind::Double || (k >= TypeKind::Vector3 && k <= TypeKind::Pose);
  }
  template <std::size_t I>
  [[gnu::always_inline]] void constructFrom(const Value& other) {
    std::construct_at(&data_, std::in_place_index<I>, *std::get_if<I>(&other.data_));
  }
  // Out of line, so that operator= stays small enough to inline where it is hot.
  [[gnu::noinline]] void assignOther(const Value& other) { data_ = other.data_; }
  // Both are plain: the old alternative needs no destructor, so construct over it.
  [[gnu::always_inline]] void copyPlain(const Value& other) {
    switch (other.data_.index()) {
      case 0:
        std::construct_at(&data_, std::in_place_index<0>);
        break;
      case 1:
        constructFrom<1>(other);
        break;
      case 2:
        constructFrom<2>(other);
        break;
      case 3:
        constructFrom<3>(other);
        break;
      case 4:
        constructFrom<4>(other);
        break;
      case 6:
        constructFrom<6>(other);
        break;
      case 7:
        constructFrom<7>(other);
        break;
      case 8:
        constructFrom<8>(other);
        break;
      default:
        data_ = other.data_;
        break;
    }
  }

  Storage data_;
};

static_assert(std::is_trivially_destructible_v<Pose> &&
                  std::is_trivially_copy_constructible_v<Pose>,
              "the plain kinds are copied over each other without destructors");
static_assert(std::variant_size_v<Value::Storage> == static_cast<std::size_t>(TypeKind::Map) + 1,
              "Value alternatives must follow TypeKind");

}  // namespace scc::model
