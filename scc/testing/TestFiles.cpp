#include "scc/testing/TestFiles.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "scc/io/XmlReader.h"
#include "scc/support/Text.h"

namespace scc::testing {
namespace fs = std::filesystem;

namespace {

void searchFolder(const fs::path& root, std::vector<std::string>& out) {
  std::vector<std::string> found;
  std::error_code ec;
  auto it =
      fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path& p = it->path();
    std::string name = p.filename().string();
    std::error_code typeEc;
    if (it->is_directory(typeEc)) {
      if (!name.empty() && name[0] == '.') it.disable_recursion_pending();
      if (fs::exists(p / "CMakeCache.txt", typeEc)) it.disable_recursion_pending();
      continue;
    }
    if (endsWith(name, kTestFileSuffix) && it->is_regular_file(typeEc)) found.push_back(p.string());
  }
  std::sort(found.begin(), found.end());
  out.insert(out.end(), found.begin(), found.end());
}

}  // namespace

std::vector<std::string> findTestFiles(const std::vector<std::string>& paths,
                                       SourceManager& sources, DiagnosticEngine& diags) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::size_t before = files.size();
      searchFolder(path, files);
      if (files.size() == before) {
        diags
            .report(Rule::NoTestsFound, SourceLoc{sources.addPath(path), 0, 0, 0},
                    "no test file (*" + std::string(kTestFileSuffix) + ") in '" + path + "'")
            .note("scc test runs the files named *" + std::string(kTestFileSuffix) +
                  " in a folder and below it; see scc-format(5), TEST FILES");
      }
      continue;
    }
    files.push_back(path);  // reading it says what is wrong with it, if anything
  }
  // A file named twice (as itself and through its folder) runs once.
  std::vector<std::string> unique;
  std::set<fs::path> seen;
  for (const std::string& f : files) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(f, ec);
    if (seen.insert(ec ? fs::path(f) : canonical).second) unique.push_back(f);
  }
  return unique;
}

std::optional<model::StatechartTestFile> readTestFile(const std::string& path,
                                                      SourceManager& sources,
                                                      DiagnosticEngine& diags) {
  auto file = io::loadFile(path, sources, diags);
  if (!file) return std::nullopt;
  return io::readTests(*file, sources, diags);
}

}  // namespace scc::testing
