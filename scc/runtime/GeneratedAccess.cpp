#include "scc/runtime/GeneratedAccess.h"

#include <mutex>
#include <type_traits>

#include "scc/runtime/Instance.h"
#include "scc/runtime/Statechart.h"

namespace scc::runtime {

// Generated accessors read and write a parameter in place. The slot and the C++ type are the
// XML's (the class's kSignature is checked when the program is built), so a number needs no
// copy of a Value and no check of its type on the way.
struct GeneratedAccessor {
  using Table = UserState::Table;

  template <typename T>
  static constexpr bool kPlain = std::is_same_v<T, bool> || std::is_same_v<T, int> ||
                                 std::is_same_v<T, float> || std::is_same_v<T, double>;

  static ParamValues& values(Instance& i, Table table) {
    return table == Table::Input ? i.inputs : table == Table::Local ? i.locals : i.outputs;
  }

  template <typename T>
  static T read(const UserState& state, Table table, std::uint32_t slot) {
    Instance& i = *state.instance_;
    std::unique_lock<std::mutex> lock;
    if (i.spec.hasRun) lock = std::unique_lock(i.paramMutex);
    const Value& v = values(i, table).values.at(slot);
    if constexpr (kPlain<T>) {
      if (const T* plain = v.get<T>()) return *plain;
    }
    return valueAs<T>(v);  // an unset value throws, naming what it found
  }

  template <typename T>
  static void write(UserState& state, Table table, std::uint32_t slot, const T& value) {
    Instance& i = *state.instance_;
    const ParamTable& spec = table == Table::Local ? i.spec.locals : i.spec.outputs;
    if constexpr (kPlain<T>) {
      if (!i.spec.hasRun && spec.params.at(slot).type == model::Type::single(TypeOf<T>::kind)) {
        values(i, table).values[slot].assign(Value(value));
        return;
      }
    }
    state.write(table, slot, toValue(value));
  }

  static bool isSet(const UserState& state, Table table, std::uint32_t slot) {
    return state.isSet(table, slot);
  }

  static EventId eventAt(const UserState& state, std::uint32_t index) {
    return state.instance_->spec.events.at(index);
  }

  static void emit(UserState& state, std::uint32_t index) {
    Event e;
    e.id = eventAt(state, index);
    e.source = state.instance_;
    e.generation = state.currentVisit();
    state.chart_->post(std::move(e));
  }
};

}  // namespace scc::runtime

namespace scc::runtime::generated {

namespace call {

template <typename T>
T input(const UserState& state, std::uint32_t slot) {
  return GeneratedAccessor::read<T>(state, GeneratedAccessor::Table::Input, slot);
}
template <typename T>
T local(const UserState& state, std::uint32_t slot) {
  return GeneratedAccessor::read<T>(state, GeneratedAccessor::Table::Local, slot);
}
template <typename T>
T output(const UserState& state, std::uint32_t slot) {
  return GeneratedAccessor::read<T>(state, GeneratedAccessor::Table::Output, slot);
}
template <typename T>
void setLocal(UserState& state, std::uint32_t slot, const T& value) {
  GeneratedAccessor::write(state, GeneratedAccessor::Table::Local, slot, value);
}
template <typename T>
void setOutput(UserState& state, std::uint32_t slot, const T& value) {
  GeneratedAccessor::write(state, GeneratedAccessor::Table::Output, slot, value);
}

}  // namespace call

bool isInputSet(const UserState& state, std::uint32_t slot) {
  return GeneratedAccessor::isSet(state, GeneratedAccessor::Table::Input, slot);
}
bool isLocalSet(const UserState& state, std::uint32_t slot) {
  return GeneratedAccessor::isSet(state, GeneratedAccessor::Table::Local, slot);
}
bool isOutputSet(const UserState& state, std::uint32_t slot) {
  return GeneratedAccessor::isSet(state, GeneratedAccessor::Table::Output, slot);
}
void emit(UserState& state, std::uint32_t event) {
  GeneratedAccessor::emit(state, event);
}
UserState::EventBuilder createEvent(const UserState& state, std::uint32_t event) {
  UserState::EventBuilder b;
  b.id = GeneratedAccessor::eventAt(state, event);
  return b;
}

// Every single type, and List(T) and Map(T) of each (scc/gen/CppNames.cpp names the same set).
#define SCC_ACCESS_FOR(T)                                               \
  template T call::input<T>(const UserState&, std::uint32_t);           \
  template T call::local<T>(const UserState&, std::uint32_t);           \
  template T call::output<T>(const UserState&, std::uint32_t);          \
  template void call::setLocal<T>(UserState&, std::uint32_t, const T&); \
  template void call::setOutput<T>(UserState&, std::uint32_t, const T&);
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
