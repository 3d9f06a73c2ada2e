#pragma once
// The property keys of a group's <Configuration> name the group's RemoteStateOfferer
// ("ArmarX.<Group>RemoteStateOfferer.KinematicUnitName = ..."). A clone renames the offerer in
// the keys, and only there: values, comments and layout of the text stay as written.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scc::clone {

// The group whose offerer a key names: "Waving" for "ArmarX.WavingRemoteStateOfferer.X";
// nullopt for other keys.
std::optional<std::string> offererGroupOfKey(std::string_view key);

struct PropertyKey {
  std::size_t offset;  // of the key in the text
  std::string key;
};

// Every property key of a configuration text: the part before '=' of each line that is not a
// comment ('#' or '!') or blank, trimmed.
std::vector<PropertyKey> propertyKeys(std::string_view text);

// The text with the offerer's group renamed in every key for which `rename` gives a new name.
std::string renameOfferersInKeys(
    std::string_view text,
    const std::function<std::optional<std::string>(std::string_view)>& rename);

}  // namespace scc::clone
