#pragma once
// The profile tree under the implicit Root (paper 4.4): defaults and configuration are chosen
// for the active profile, else its nearest ancestor, else the profile-less one.
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/support/SourceLocation.h"

namespace scc::model {

struct Profile {
  std::string name;
  const Profile* parent = nullptr;
  std::vector<const Profile*> children;
  std::vector<std::string> packages;  // <Package name> children, as written
  SourceLoc loc;                      // where it was first defined (invalid for Root)
};

class ProfileTree {
 public:
  static constexpr std::string_view kRoot = "Root";

  ProfileTree();
  ProfileTree(const ProfileTree&) = delete;
  ProfileTree& operator=(const ProfileTree&) = delete;
  ProfileTree(ProfileTree&&) = default;
  ProfileTree& operator=(ProfileTree&&) = default;

  // Adds `name` under `parent`. If the profile exists already under the same parent the
  // definitions merge (packages are added); under another parent returns the existing one
  // in `conflict` and changes nothing.
  const Profile* add(std::string_view parent, std::string_view name, SourceLoc loc,
                     const Profile** conflict = nullptr);
  void addPackage(std::string_view profile, std::string package);

  [[nodiscard]] const Profile* find(std::string_view name) const;
  [[nodiscard]] const Profile& root() const { return profiles_.front(); }
  // P, its parent, ..., Root.
  [[nodiscard]] std::vector<std::string> lineage(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> names() const;  // Root first, then depth-first

 private:
  Profile* findMutable(std::string_view name);
  std::deque<Profile> profiles_;  // stable addresses
};

}  // namespace scc::model
