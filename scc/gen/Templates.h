#pragma once
// The code generator's templates: kainjow mustache files in templates/ (installed to
// <prefix>/share/scc/templates), read at run time so that the output can be changed without
// rebuilding scc.
#include <filesystem>
#include <kainjow/mustache.hpp>
#include <map>
#include <memory>
#include <string>

#include "scc/support/DiagnosticEngine.h"

namespace scc::gen {

class TemplateSet {
 public:
  // Loads every *.mustache file of `dir`; reports unreadable or malformed templates.
  static std::unique_ptr<TemplateSet> load(const std::filesystem::path& dir, SourceManager& sources,
                                           DiagnosticEngine& diags);
  ~TemplateSet();
  [[nodiscard]] bool has(const std::string& name) const;
  // Renders template `name` ("state.generated.h") with the data.
  [[nodiscard]] std::string render(const std::string& name,
                                   const kainjow::mustache::data& data) const;

 private:
  TemplateSet();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// <prefix>/share/scc/templates for an installed scc, the source tree's templates/ otherwise.
std::filesystem::path defaultTemplatesDir();

}  // namespace scc::gen
