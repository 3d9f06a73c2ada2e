#include "scc/tooling/SharedPch.h"

#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/FrontendActions.h>

#include "scc/support/Files.h"
#include "scc/tooling/ClangRunner.h"

namespace scc::tooling {
namespace fs = std::filesystem;

namespace {

// Writes the PCH to a chosen file (ClangTool removes -o from the command).
class PchAction : public clang::GeneratePCHAction {
 public:
  explicit PchAction(std::string out) : out_(std::move(out)) {}

 protected:
  bool BeginInvocation(clang::CompilerInstance& ci) override {
    ci.getFrontendOpts().OutputFile = out_;
    return true;
  }

 private:
  std::string out_;
};

}  // namespace

std::optional<fs::path> buildSharedPch(const std::vector<std::string>& headers,
                                       const std::vector<std::string>& args, const fs::path& dir,
                                       std::string& error) {
  fs::path source = dir / "scc-shared.h";
  fs::path pch = dir / "scc-shared.h.pch";
  std::string text;
  for (const std::string& h : headers)
    text += "#include <" + h + ">\n";
  if (!writeFileIfChanged(source, text, error)) return std::nullopt;
  // Template instantiations the headers need are done once, in the PCH, instead of at the end
  // of every translation unit that uses it (most of an otherwise empty unit's time).
  std::vector<std::string> pchArgs = args;
  pchArgs.emplace_back("-fpch-instantiate-templates");
  RunSpec spec{{source}, pchArgs, {}};
  FileParser parser(spec, {});
  auto failure =
      parser.parse(source, [&] { return std::make_unique<PchAction>(pch.string()); }, nullptr);
  if (failure) {
    error = failure->message;
    return std::nullopt;
  }
  return pch;
}

}  // namespace scc::tooling
