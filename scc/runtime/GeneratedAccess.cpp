#include "scc/runtime/GeneratedAccess.h"

namespace scc::runtime::generated {

template <typename T>
T input(const UserState& state, std::uint32_t slot) {
  return valueAs<T>(state.inputAt(slot));
}
template <typename T>
T local(const UserState& state, std::uint32_t slot) {
  return valueAs<T>(state.localAt(slot));
}
template <typename T>
T output(const UserState& state, std::uint32_t slot) {
  return valueAs<T>(state.outputAt(slot));
}
template <typename T>
void setLocal(UserState& state, std::uint32_t slot, const T& value) {
  state.setLocalAt(slot, toValue(value));
}
template <typename T>
void setOutput(UserState& state, std::uint32_t slot, const T& value) {
  state.setOutputAt(slot, toValue(value));
}

// Every single type, and List(T) and Map(T) of each (scc/gen/CppNames.cpp names the same set).
#define SCC_ACCESS_FOR(T)                                         \
  template T input<T>(const UserState&, std::uint32_t);           \
  template T local<T>(const UserState&, std::uint32_t);           \
  template T output<T>(const UserState&, std::uint32_t);          \
  template void setLocal<T>(UserState&, std::uint32_t, const T&); \
  template void setOutput<T>(UserState&, std::uint32_t, const T&);
#define SCC_ACCESS_ALL(T)        \
  SCC_ACCESS_FOR(T)              \
  SCC_ACCESS_FOR(std::vector<T>) \
  SCC_ACCESS_FOR(SCC_MAP_OF(T))
#define SCC_MAP_OF(T) std::map<std::string, T>

SCC_ACCESS_ALL(bool)
SCC_ACCESS_ALL(int)
SCC_ACCESS_ALL(float)
SCC_ACCESS_ALL(double)
SCC_ACCESS_ALL(std::string)
SCC_ACCESS_ALL(Eigen::Vector3f)
SCC_ACCESS_ALL(Eigen::Quaternionf)
SCC_ACCESS_ALL(Eigen::Matrix4f)
SCC_ACCESS_ALL(FramedPosition)
SCC_ACCESS_ALL(FramedDirection)
SCC_ACCESS_ALL(FramedOrientation)
SCC_ACCESS_ALL(FramedPose)
SCC_ACCESS_ALL(Eigen::MatrixXf)
SCC_ACCESS_ALL(ChannelRef)
SCC_ACCESS_ALL(DatafieldRef)

}  // namespace scc::runtime::generated
