#pragma once
// What the component servants and clients share: Eigen and model values to and from their
// Slice forms (wire/Components.ice), and the error rules. A servant turns the
// component's std::invalid_argument / std::out_of_range into the Slice exceptions; a client
// turns them back, and any other Ice error into std::runtime_error naming the call, so a state
// using a remote component fails exactly as with a local one.
#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>

#include "scc/model/Value.h"
#include "scc/wire/Components.h"

namespace scc::wire {

Vector3f toIce(const Eigen::Vector3f& v);
Eigen::Vector3f toEigen(const Vector3f& v);
Pose toIce(const Eigen::Matrix4f& pose);
Eigen::Matrix4f toEigen(const Pose& pose);
TypedValue toIce(const model::Value& value);
// Throws std::runtime_error when the value does not parse as its type.
model::Value toValue(const TypedValue& value);

// Runs a component's call in a servant, mapping its argument errors to the Slice exceptions.
template <typename F>
auto served(F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw InvalidArgument(e.what());
  } catch (const std::out_of_range& e) {
    throw OutOfRange(e.what());
  }
}

[[noreturn]] void throwRemoteFailure(const char* component, const char* call,
                                     const Ice::Exception& e);

// Runs a proxy call in a client: "HandUnit.close over Ice failed: ..." for a transport error.
template <typename F>
auto remoteCall(const char* component, const char* call, F&& f) {
  try {
    return f();
  } catch (const InvalidArgument& e) {
    throw std::invalid_argument(e.reason);
  } catch (const OutOfRange& e) {
    throw std::out_of_range(e.reason);
  } catch (const Ice::Exception& e) {
    throwRemoteFailure(component, call, e);
  }
}

}  // namespace scc::wire
