#include "scc/wire/ComponentWire.h"

#include "scc/json/ValueCodec.h"

namespace scc::wire {

Vector3f toIce(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}

Eigen::Vector3f toEigen(const Vector3f& v) {
  return {v.x, v.y, v.z};
}

Pose toIce(const Eigen::Matrix4f& pose) {
  return {toIce(Eigen::Vector3f(pose.block<3, 1>(0, 3))),
          toIce(Eigen::Vector3f(pose.block<3, 1>(0, 0))),
          toIce(Eigen::Vector3f(pose.block<3, 1>(0, 1))),
          toIce(Eigen::Vector3f(pose.block<3, 1>(0, 2)))};
}

Eigen::Matrix4f toEigen(const Pose& pose) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 1>(0, 0) = toEigen(pose.xAxis);
  m.block<3, 1>(0, 1) = toEigen(pose.yAxis);
  m.block<3, 1>(0, 2) = toEigen(pose.zAxis);
  m.block<3, 1>(0, 3) = toEigen(pose.position);
  return m;
}

TypedValue toIce(const model::Value& value) {
  return {value.type().docName(), json::encodePlainValue(value)};
}

model::Value toValue(const TypedValue& value) {
  model::Type type = model::Type::parse(value.type);
  if (!type.valid())
    throw std::runtime_error("a datafield over Ice has the unknown type '" + value.type + "'");
  auto parsed = json::parseAnyValue(value.json, type);
  if (!parsed)
    throw std::runtime_error("a datafield over Ice does not parse: " + parsed.error().message);
  return std::move(*parsed);
}

void throwRemoteFailure(const char* component, const char* call, const Ice::Exception& e) {
  std::string why = e.ice_id();
  // A servant's other exceptions arrive as UnknownException carrying their message.
  if (const auto* unknown = dynamic_cast<const Ice::UnknownException*>(&e))
    why += ": " + unknown->unknown;
  throw std::runtime_error(std::string(component) + "." + call + " over Ice failed: " + why);
}

}  // namespace scc::wire
