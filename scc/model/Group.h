#pragma once
// A statechart group (<Group>.scgxml): the unit of distribution and of C++ namespaces.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/model/State.h"
#include "scc/support/SourceLocation.h"

namespace scc::model {

enum class Visibility { Private, Public };

// One <State filename visibility> entry of the group, and the state read from that file.
struct StateEntry {
  std::string filename;
  std::optional<std::string> visibilityText;  // as written; absent means private
  SourceLoc loc;
  std::shared_ptr<State> state;  // null if the file is missing or unreadable
  FileId file = kNoFile;         // the state file, if it was read

  [[nodiscard]] Visibility visibility() const {
    return visibilityText && *visibilityText == "public" ? Visibility::Public : Visibility::Private;
  }
};

struct Proxy {
  std::string value;  // "<Lib>.<member>"
  SourceLoc loc;
};

// Ice-style property lines for one profile, kept as written.
struct Configuration {
  std::string profileName;
  std::string text;
  SourceLoc loc;
};

struct Group {
  std::string name;
  std::string package;
  std::optional<std::string> generateContext;  // as written
  std::vector<Proxy> proxies;
  bool configurationsPresent = false;
  std::vector<Configuration> configurations;
  std::vector<StateEntry> states;
  SourceLoc loc;
  std::filesystem::path file;  // the .scgxml
  std::filesystem::path dir;   // its folder

  [[nodiscard]] const StateEntry* findStateByUuid(std::string_view uuid) const;
  [[nodiscard]] const StateEntry* findStateByName(std::string_view stateName) const;
  // "<Group>RemoteStateOfferer", the proxyName other groups use.
  [[nodiscard]] std::string offererName() const { return name + "RemoteStateOfferer"; }
};

// "GraspObjectGroupRemoteStateOfferer" -> "GraspObjectGroup"; nullopt if the suffix is missing.
std::optional<std::string> groupNameFromOfferer(std::string_view proxyName);

}  // namespace scc::model
