// The scc command line: CLI11 lives in this file only (it is slow to compile). Each subcommand
// fills its options struct (Commands.h) and is run by its own file.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "scc/cli/Commands.h"

namespace {

using namespace scc::cli;

void addPackagePath(CLI::App& app, PackagePathOptions& o) {
  app.add_option("--package-path,-P", o.packagePath,
                 "Folder searched (recursively) for statechart groups; repeatable, searched in order before "
                 "SCC_PACKAGE_PATH and scc's own packages")
      ->type_name("DIR");
  app.add_flag("--no-default-package-path", o.noDefaultPackagePath,
               "Do not search the packages scc ships (SccUtility, ...)");
}

void addDiagnostics(CLI::App& app, DiagnosticOptions& o, bool withWerror) {
  app.add_option("--diagnostics-format", o.format, "How diagnostics are printed: text (to stderr), json or sarif (to stdout)")
      ->check(CLI::IsMember({"text", "json", "sarif"}))
      ->type_name("FORMAT");
  app.add_option("--color", o.color, "Colour text diagnostics: auto, always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->type_name("WHEN");
  app.add_flag("--no-caret", o.noCaret, "Do not show the source line under each diagnostic");
  if (withWerror) app.add_flag("--Werror", o.werror, "Treat warnings as errors (also spelt -Werror)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scc - a toolchain for ArmarX statecharts: validate, generate, clone and run statechart groups.\n"
               "See scc(1) and scc-<command>(1).",
               "scc"};
  app.set_version_flag("--version", std::string("scc ") + SCC_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  ValidateOptions validate;
  CLI::App* cmdValidate = app.add_subcommand("validate", "Check statechart groups against the schema and the rules of the format");
  addPackagePath(*cmdValidate, validate.paths);
  addDiagnostics(*cmdValidate, validate.diagnostics, true);
  cmdValidate->add_option("--profile", validate.profile, "Check defaults and required inputs for this profile only")
      ->type_name("PROFILE");
  cmdValidate->add_option("--unresolved", validate.unresolved,
                          "Severity of a RemoteState whose group is not on the package path: error or warn")
      ->check(CLI::IsMember({"error", "warn"}))
      ->type_name("SEVERITY");
  cmdValidate->add_option("PATH", validate.inputs, "Group file (*.scgxml), package folder or folder to search")
      ->required();

  FormatOptions format;
  CLI::App* cmdFormat = app.add_subcommand("format", "Rewrite statechart files in canonical (editor) form");
  addDiagnostics(*cmdFormat, format.diagnostics, false);
  cmdFormat->add_flag("--check", format.check, "Change nothing; report the files that are not canonical (exit 1)");
  cmdFormat->add_option("FILE", format.files, "State (*.xml), group (*.scgxml) or profiles file")->required();

  // Compilers spell it -Werror; CLI11 only knows one-dash options of one letter.
  std::vector<std::string> args;
  for (int i = argc - 1; i > 0; --i) {
    std::string a = argv[i];
    args.push_back(a == "-Werror" ? "--Werror" : a);
  }
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }

  try {
    if (cmdValidate->parsed()) return runValidate(validate);
    if (cmdFormat->parsed()) return runFormat(format);
  } catch (const std::exception& e) {
    std::cerr << "scc: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitUsage;
}
