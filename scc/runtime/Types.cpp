#include "scc/runtime/Types.h"

namespace scc::runtime {
namespace {

model::Vector3 vec(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}
Eigen::Vector3f vec(const model::Vector3& v) {
  return {v.x, v.y, v.z};
}
model::Quaternion quat(const Eigen::Quaternionf& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
Eigen::Quaternionf quat(const model::Quaternion& q) {
  return {q.qw, q.qx, q.qy, q.qz};
}

model::Pose pose(const Eigen::Matrix4f& m) {
  Eigen::Quaternionf q(m.block<3, 3>(0, 0));
  return {vec(Eigen::Vector3f(m.block<3, 1>(0, 3))), quat(q)};
}
Eigen::Matrix4f pose(const model::Pose& p) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = quat(p.orientation).normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = vec(p.position);
  return m;
}

template <typename T>
const T& expect(const Value& v, model::TypeKind kind) {
  const T* p = v.get<T>();
  if (p == nullptr) throwTypeError(v, kind);
  return *p;
}

}  // namespace

void throwTypeError(const Value& v, model::TypeKind wanted) {
  std::string found = v.isSet() ? v.type().docName() : std::string("an unset value");
  throw TypeError("expected a value of type " + std::string(model::docNameOf(wanted)) + ", found " +
                  found);
}

Value toValue(bool v) {
  return v;
}
Value toValue(int v) {
  return static_cast<std::int32_t>(v);
}
Value toValue(float v) {
  return v;
}
Value toValue(double v) {
  return v;
}
Value toValue(const std::string& v) {
  return v;
}
Value toValue(const char* v) {
  return std::string(v);
}
Value toValue(const Eigen::Vector3f& v) {
  return vec(v);
}
Value toValue(const Eigen::Quaternionf& v) {
  return quat(v);
}
Value toValue(const Eigen::Matrix4f& v) {
  return pose(v);
}
Value toValue(const FramedPosition& v) {
  return model::FramedPosition{vec(v.position), {v.frame, v.agent}};
}
Value toValue(const FramedDirection& v) {
  return model::FramedDirection{vec(v.direction), {v.frame, v.agent}};
}
Value toValue(const FramedOrientation& v) {
  return model::FramedOrientation{quat(v.orientation), {v.frame, v.agent}};
}
Value toValue(const FramedPose& v) {
  return model::FramedPose{pose(v.pose), {v.frame, v.agent}};
}
Value toValue(const Eigen::MatrixXf& v) {
  model::Matrix m;
  m.rows = static_cast<std::int32_t>(v.rows());
  m.cols = static_cast<std::int32_t>(v.cols());
  m.data.assign(v.data(), v.data() + v.size());
  return m;
}
Value toValue(const ChannelRef& v) {
  return v;
}
Value toValue(const DatafieldRef& v) {
  return v;
}

void fromValue(const Value& v, bool& out) {
  out = expect<bool>(v, model::TypeKind::Bool);
}
void fromValue(const Value& v, int& out) {
  out = expect<std::int32_t>(v, model::TypeKind::Int);
}
void fromValue(const Value& v, float& out) {
  out = expect<float>(v, model::TypeKind::Float);
}
void fromValue(const Value& v, double& out) {
  out = expect<double>(v, model::TypeKind::Double);
}
void fromValue(const Value& v, std::string& out) {
  out = expect<std::string>(v, model::TypeKind::String);
}
void fromValue(const Value& v, Eigen::Vector3f& out) {
  out = vec(expect<model::Vector3>(v, model::TypeKind::Vector3));
}
void fromValue(const Value& v, Eigen::Quaternionf& out) {
  out = quat(expect<model::Quaternion>(v, model::TypeKind::Quaternion));
}
void fromValue(const Value& v, Eigen::Matrix4f& out) {
  out = pose(expect<model::Pose>(v, model::TypeKind::Pose));
}
void fromValue(const Value& v, FramedPosition& out) {
  const auto& p = expect<model::FramedPosition>(v, model::TypeKind::FramedPosition);
  out = {vec(p.position), p.frame.frame, p.frame.agent};
}
void fromValue(const Value& v, FramedDirection& out) {
  const auto& p = expect<model::FramedDirection>(v, model::TypeKind::FramedDirection);
  out = {vec(p.direction), p.frame.frame, p.frame.agent};
}
void fromValue(const Value& v, FramedOrientation& out) {
  const auto& p = expect<model::FramedOrientation>(v, model::TypeKind::FramedOrientation);
  out = {quat(p.orientation), p.frame.frame, p.frame.agent};
}
void fromValue(const Value& v, FramedPose& out) {
  const auto& p = expect<model::FramedPose>(v, model::TypeKind::FramedPose);
  out = {pose(p.pose), p.frame.frame, p.frame.agent};
}
void fromValue(const Value& v, Eigen::MatrixXf& out) {
  const auto& m = expect<model::Matrix>(v, model::TypeKind::Matrix);
  out = Eigen::Map<const Eigen::MatrixXf>(m.data.data(), m.rows, m.cols);
}
void fromValue(const Value& v, ChannelRef& out) {
  out = expect<ChannelRef>(v, model::TypeKind::ChannelRef);
}
void fromValue(const Value& v, DatafieldRef& out) {
  out = expect<DatafieldRef>(v, model::TypeKind::DatafieldRef);
}

}  // namespace scc::runtime
