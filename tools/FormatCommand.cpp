// scc format: rewrite statechart files in canonical (editor) form, or --check that they are.
#include <algorithm>
#include <iostream>
#include <string_view>
#include <utility>

#include "scc/io/Canonical.h"
#include "scc/io/XmlReader.h"
#include "scc/support/Files.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace {

// The start of the first line where `actual` and `canonical` differ, and that line as scc
// would write it (empty when the canonical text ends there).
std::pair<std::size_t, std::string_view> firstDifference(std::string_view actual,
                                                         std::string_view canonical) {
  std::size_t n = std::min(actual.size(), canonical.size());
  std::size_t i = 0;
  while (i < n && actual[i] == canonical[i])
    ++i;
  std::size_t lineStart = actual.rfind('\n', i == 0 ? 0 : i - 1);
  lineStart = lineStart == std::string_view::npos || i == 0 ? 0 : lineStart + 1;
  std::string_view wanted = canonical.substr(std::min(lineStart, canonical.size()));
  return {lineStart, wanted.substr(0, wanted.find('\n'))};
}

void reportNotCanonical(Session& session, FileId file, const std::string& path,
                        std::string_view canonical) {
  auto [offset, wanted] = firstDifference(session.sources.contents(file), canonical);
  auto& d = session.diags.report(Rule::NotCanonical, session.sources.locationOf(file, offset),
                                 "file is not in canonical form; run 'scc format " + path + "'");
  if (wanted.empty()) {
    d.note("scc format ends the file here");
    return;
  }
  // Indentation is a common difference: show tabs, which would otherwise look like spaces.
  std::string shown;
  for (char c : wanted)
    shown += c == '\t' ? std::string("\\t") : std::string(1, c);
  d.note("scc format writes this line as \"" + shown + "\"");
}

}  // namespace

int runFormat(const FormatOptions& options) {
  Session session(options.diagnostics);
  for (const std::string& path : options.files) {
    auto file = io::loadFile(path, session.sources, session.diags);
    if (!file) continue;
    auto canonical = io::canonicalText(*file, session.sources, session.diags);
    if (!canonical) continue;
    if (*canonical == session.sources.contents(*file)) continue;
    if (options.check) {
      reportNotCanonical(session, *file, path, *canonical);
      continue;
    }
    std::string error;
    if (!writeFileIfChanged(path, *canonical, error)) {
      session.diags.report(Rule::IoUnreadable, SourceLoc{*file, 0, 0, 0},
                           "cannot rewrite the file: " + error);
      continue;
    }
    std::cerr << "formatted " << path << '\n';
  }
  return session.finish();
}

}  // namespace scc::tools
