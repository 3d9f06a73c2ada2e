// TrickyGroup's helper: the group's name in this comment stays as it is.
#pragma once

#include <string>

#define TRICKY_NAMESPACE TrickyGroup

namespace other {
// Same name as the group's class, in another namespace: not the group's, so it stays.
class TrickyGroupHelper {
public:
  static std::string where() { return "other"; }
};
}  // namespace other

namespace TrickyGroup {

class TrickyGroupHelper {
public:
  static std::string greeting(const std::string& name) { return "Hello, " + name + "!"; }
  // Exactly the group's name: a name the code uses (the origin of a result), so it changes.
  static std::string origin() { return "TrickyGroup"; }
  // Only contains the group's name: text, so it stays.
  static std::string motto() { return "TrickyGroup greets everyone"; }
};

}  // namespace TrickyGroup
