#pragma once
// Line numbers for URDF diagnostics. urdfdom says what is wrong but not where; this reads the
// same text with libxml2 (the project's XML parser) to find the line of a <link> or <joint> by
// name, and the line and message of the first well-formedness error.
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace scc::sim {

class UrdfLines {
 public:
  explicit UrdfLines(const std::string& xml);
  // The line of <element name="name"> (element "link" or "joint"), if there is one.
  [[nodiscard]] std::optional<int> line(const std::string& element, const std::string& name) const;
  // When the text is not well-formed XML: the line and libxml2's message.
  [[nodiscard]] const std::optional<std::pair<int, std::string>>& syntaxError() const {
    return syntaxError_;
  }

 private:
  std::map<std::pair<std::string, std::string>, int> lines_;
  std::optional<std::pair<int, std::string>> syntaxError_;
};

}  // namespace scc::sim
