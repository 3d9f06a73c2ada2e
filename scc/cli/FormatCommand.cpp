// scc format: rewrite statechart files in canonical (editor) form, or --check that they are.
#include <iostream>

#include "scc/cli/Commands.h"
#include "scc/cli/Session.h"
#include "scc/io/Canonical.h"
#include "scc/io/XmlReader.h"
#include "scc/support/Files.h"

namespace scc::cli {

int runFormat(const FormatOptions& options) {
  Session session(options.diagnostics);
  for (const std::string& path : options.files) {
    auto file = io::loadFile(path, session.sources, session.diags);
    if (!file) continue;
    auto canonical = io::canonicalText(*file, session.sources, session.diags);
    if (!canonical) continue;
    if (*canonical == session.sources.contents(*file)) continue;
    if (options.check) {
      session.diags.report(Rule::NotCanonical, SourceLoc{*file, 0, 0, 0},
                           "file is not in canonical form; run 'scc format " + path + "'");
      continue;
    }
    std::string error;
    if (!writeFileIfChanged(path, *canonical, error)) {
      session.diags.report(Rule::IoUnreadable, SourceLoc{*file, 0, 0, 0}, "cannot rewrite the file: " + error);
      continue;
    }
    std::cerr << "formatted " << path << '\n';
  }
  return session.finish();
}

}  // namespace scc::cli
