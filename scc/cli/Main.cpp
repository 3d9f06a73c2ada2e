// The scc command line: CLI11 lives in this file only (it is slow to compile). Each subcommand
// fills its options struct (Commands.h) and is run by its own file.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "scc/cli/Commands.h"

#ifdef SCC_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace {

using namespace scc::cli;

void addPackagePath(CLI::App& app, PackagePathOptions& o) {
  app.add_option("--package-path,-P", o.packagePath,
                 "Folder searched (recursively) for statechart groups; repeatable, searched in "
                 "order before "
                 "SCC_PACKAGE_PATH and scc's own packages")
      ->type_name("DIR")
      ->allow_extra_args(false);
  app.add_flag("--no-default-package-path", o.noDefaultPackagePath,
               "Do not search the packages scc ships (SccUtility, ...)");
}

void addDiagnostics(CLI::App& app, DiagnosticOptions& o, bool withWerror) {
  app.add_option("--diagnostics-format", o.format,
                 "How diagnostics are printed: text (to stderr), json or sarif (to stdout)")
      ->check(CLI::IsMember({"text", "json", "sarif"}))
      ->type_name("FORMAT");
  app.add_option("--color", o.color, "Colour text diagnostics: auto, always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->type_name("WHEN");
  app.add_flag("--no-caret", o.noCaret, "Do not show the source line under each diagnostic");
  if (withWerror)
    app.add_flag("--Werror", o.werror, "Treat warnings as errors (also spelt -Werror)");
}

}  // namespace

int main(int argc, char** argv) {
#ifdef SCC_WITH_MIMALLOC
  // 2 MiB pages for the heap: loading a 10k-state package touched ~40k fresh 4 KiB pages, and a
  // page fault costs ~15 us in a VM, a third of scc validate's and generate's time
  // (bench/README.md).
  mi_option_enable(mi_option_large_os_pages);
  mi_option_set(mi_option_eager_commit_delay, 0);  // the worker threads' first segments too
  mi_option_disable(mi_option_allow_decommit);     // a short-lived process: keep what it freed
#endif
  CLI::App app{
      "scc - a toolchain for ArmarX statecharts: validate, generate, clone and run statechart "
      "groups.\n"
      "See scc(1) and scc-<command>(1).",
      "scc"};
  app.set_version_flag("--version", std::string("scc ") + SCC_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  ValidateOptions validate;
  CLI::App* cmdValidate = app.add_subcommand(
      "validate", "Check statechart groups against the schema and the rules of the format");
  addPackagePath(*cmdValidate, validate.paths);
  addDiagnostics(*cmdValidate, validate.diagnostics, true);
  cmdValidate
      ->add_option("--profile", validate.profile,
                   "Check defaults and required inputs for this profile only")
      ->type_name("PROFILE");
  cmdValidate
      ->add_option(
          "--unresolved", validate.unresolved,
          "Severity of a RemoteState whose group is not on the package path: error or warn")
      ->check(CLI::IsMember({"error", "warn"}))
      ->type_name("SEVERITY");
  cmdValidate
      ->add_option("PATH", validate.inputs,
                   "Group file (*.scgxml), package folder or folder to search")
      ->required();

  RunOptions run;
  CLI::App* cmdRun = app.add_subcommand(
      "run", "Execute a state of a group as the top-level state (validates first)");
  addPackagePath(*cmdRun, run.paths);
  addDiagnostics(*cmdRun, run.diagnostics, true);
  cmdRun
      ->add_option("--profile", run.profile,
                   "Profile for defaults and configuration (default: Root)")
      ->type_name("PROFILE");
  cmdRun->add_flag("--single-process", run.singleProcess,
                   "Run every group in this process; by default every group but the top state's "
                   "runs in its own scc-offerer process");
  cmdRun
      ->add_option("--input,-i", run.inputs,
                   "Input of the top state, as JSON (5, \"text\", {\"x\":1,...}, [..]); repeatable")
      ->type_name("NAME=JSON")
      ->allow_extra_args(false);
  cmdRun
      ->add_option("--trace", run.trace,
                   "Write every event, state entry/exit and transition as JSON lines")
      ->type_name("FILE.jsonl");
  cmdRun->add_option("--result", run.result, "Write the end state, outputs and duration as JSON")
      ->type_name("FILE.json");
  cmdRun
      ->add_option("--timeout-ms", run.timeoutMs,
                   "Stop the run (onBreak) after N milliseconds; exit 3")
      ->type_name("N")
      ->check(CLI::Validator(
          [](const std::string& text) {
            // CLI11's PositiveNumber names its range with DBL_MAX written out (309 digits).
            long ms = 0;
            return CLI::detail::lexical_cast(text, ms) && ms > 0 ? std::string()
                                                                : "must be a whole number of milliseconds above 0, got " + text;
          },
          "N > 0"));
  cmdRun
      ->add_option("--plugin", run.plugins,
                   "Load this group plugin (lib<Group>Plugin.so); repeatable")
      ->type_name("FILE")
      ->allow_extra_args(false);
  cmdRun
      ->add_option("--plugin-path", run.pluginPaths,
                   "Folder searched for group plugins; repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);
  // Simulated robots (sim_ode/, see scc-run(1) "SIMULATED ROBOTS").
  cmdRun
      ->add_option("--scene", run.scene,
                   "Simulate this scene (robot, tables, objects) and offer its robot's components")
      ->type_name("FILE.scene.json");
  cmdRun->add_option("--robot", run.robot, "Simulate this robot alone (its side file next to it)")
      ->type_name("FILE.urdf");
  cmdRun
      ->add_option("--sim-speed", run.simSpeed,
                   "Simulated time per wall time: N (default 1) or max")
      ->type_name("N|max");
  cmdRun
      ->add_option("--sim-record", run.simRecord,
                   "Write the robot's joint angles every 10 ms of simulated time to FILE (CSV)")
      ->type_name("FILE.csv");
  cmdRun
      ->add_option("--scenario", run.scenario,
                   "Offer only the simulated components this ArmarX scenario lists (its "
                   "applications); its KinematicUnitSimulation config may name the robot")
      ->type_name("FILE.scx");
  cmdRun->add_flag("--sim-offerers", run.simOfferers,
                   "With a simulated robot, run every group but the top state's in its own "
                   "scc-offerer anyway; they use the robot's components over Ice (served here)");
  cmdRun
      ->add_option("--locator", run.locator,
                   "Use the offerers deployed with scc deploy, found through this IceGrid locator "
                   "(\"IceGrid/Locator:tcp -h HOST -p 4061\"), instead of starting them")
      ->type_name("PROXY");
  cmdRun
      ->add_option("--ice-config", run.iceConfig,
                   "Ice properties for the deployed offerers (Ice.Default.Locator, ...)")
      ->type_name("FILE");
  cmdRun
      ->add_option("--component-timeout-ms", run.componentTimeoutMs,
                   "Without a simulated robot, how long the top state's group waits for the "
                   "components its Proxies name (Ice objects found through the locator)")
      ->capture_default_str()
      ->type_name("MS");
  cmdRun->add_option("GROUPFILE", run.groupFile, "The group file (*.scgxml)")->required();
  cmdRun->add_option("STATE", run.state, "The state to run")->required();

  DeployOptions deploy;
  CLI::App* cmdDeploy = app.add_subcommand(
      "deploy",
      "Write an IceGrid application descriptor: one scc-offerer server per group a statechart "
      "uses, on the hosts named");
  cmdDeploy->footer(
      "Example: scc deploy --host a=10.0.0.1 --host b=10.0.0.2 --place ArmGroup=b -o app.xml "
      "Main.scgxml\nthen: icegridadmin -e 'application add app.xml'; scc run --locator "
      "'IceGrid/Locator:tcp -h 10.0.0.1 -p 4061' Main.scgxml STATE. See scc-deploy(1).");
  addPackagePath(*cmdDeploy, deploy.paths);
  addDiagnostics(*cmdDeploy, deploy.diagnostics, true);
  cmdDeploy
      ->add_option("--profile", deploy.profile, "Profile the offerers run with (default: Root)")
      ->type_name("PROFILE");
  cmdDeploy
      ->add_option("--host", deploy.hosts,
                   "An IceGrid node and the address its offerers listen on; repeatable")
      ->type_name("NODE=ADDRESS")
      ->allow_extra_args(false)
      ->required();
  cmdDeploy->add_option("--place", deploy.places, "Run the offerer of GROUP on NODE; repeatable")
      ->type_name("GROUP=NODE")
      ->allow_extra_args(false);
  cmdDeploy
      ->add_option("--default-node", deploy.defaultNode,
                   "Node of the groups not --placed (default: the first --host)")
      ->type_name("NODE");
  cmdDeploy
      ->add_option("-o,--output", deploy.output,
                   "Write the descriptor here (default: standard output); an existing file only "
                   "with --force")
      ->type_name("FILE");
  cmdDeploy->add_flag("--force", deploy.force, "Replace an existing output file");
  cmdDeploy
      ->add_option("--application", deploy.application,
                   "IceGrid application name (default: the group's name)")
      ->type_name("NAME");
  cmdDeploy
      ->add_option("--offerer", deploy.offerer,
                   "Path of scc-offerer on the nodes (default: the one next to this scc)")
      ->type_name("PATH");
  cmdDeploy->add_flag("--include-top", deploy.includeTop,
                      "Also deploy the offerer of GROUPFILE's own group (scc run runs it itself)");
  cmdDeploy->add_option("--plugin", deploy.plugins, "Group plugin every offerer loads; repeatable")
      ->type_name("FILE")
      ->allow_extra_args(false);
  cmdDeploy
      ->add_option("--plugin-path", deploy.pluginPaths,
                   "Folder the offerers search for group plugins; repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);
  cmdDeploy
      ->add_option("GROUPFILE", deploy.groupFile,
                   "The group file (*.scgxml) of the statechart's top state")
      ->required();

  GenerateOptions generate;
  CLI::App* cmdGenerate = app.add_subcommand(
      "generate", "Write typed C++ wrappers, the plugin entry and user-code skeletons");
  addPackagePath(*cmdGenerate, generate.paths);
  addDiagnostics(*cmdGenerate, generate.diagnostics, true);
  cmdGenerate
      ->add_option("-o,--output", generate.outDir,
                   "Folder for the generated files (one subfolder per group)")
      ->type_name("OUTDIR")
      ->required();
  cmdGenerate
      ->add_option("--skeletons", generate.skeletons,
                   "Write <State>.h/.cpp here for the states that have none; existing files are "
                   "never touched")
      ->type_name("SRCDIR");
  cmdGenerate
      ->add_option("--user-code", generate.userCode,
                   "Where the states' <State>.h files are (default: the group's folder)")
      ->type_name("DIR");
  cmdGenerate
      ->add_option("--templates", generate.templates,
                   "Mustache templates to use instead of scc's own")
      ->type_name("DIR");
  cmdGenerate->add_flag("--list-outputs", generate.listOutputs,
                        "Print the files that would be generated; write nothing");
  cmdGenerate->add_flag("--list-inputs", generate.listInputs,
                        "Print the XML files the generated code depends on; write nothing");
  cmdGenerate
      ->add_option(
          "--depfile", generate.depfile,
          "Also write the XML files the outputs depend on, as a Makefile rule (for CMake/Ninja)")
      ->type_name("FILE");
  cmdGenerate->add_option("GROUPFILE", generate.groupFiles, "Group files (*.scgxml)")->required();

  FormatOptions format;
  CLI::App* cmdFormat =
      app.add_subcommand("format", "Rewrite statechart files in canonical (editor) form");
  addDiagnostics(*cmdFormat, format.diagnostics, false);
  cmdFormat->add_flag("--check", format.check,
                      "Change nothing; report the files that are not canonical (exit 1)");
  cmdFormat->add_option("FILE", format.files, "State (*.xml), group (*.scgxml) or profiles file")
      ->required();

  CloneOptions clone;
  CLI::App* cmdClone = app.add_subcommand(
      "clone",
      "Copy groups, and the groups they use, under a prefix for another robot (C++ code included)");
  addPackagePath(*cmdClone, clone.paths);
  addDiagnostics(*cmdClone, clone.diagnostics, true);
  cmdClone
      ->add_option("--prefix", clone.prefix,
                   "The clones are named <PREFIX><Group>; a <PREFIX><Group> that exists is reused")
      ->type_name("PREFIX")
      ->required();
  cmdClone
      ->add_option("--into", clone.into,
                   "Package folder the clones go to "
                   "(<PACKAGEDIR>/source/<Package>/statecharts/<Group>); default: "
                   "beside each original")
      ->type_name("PACKAGEDIR");
  cmdClone->add_flag("--dry-run", clone.dryRun,
                     "Print the plan and the files that would be written; write nothing");
  cmdClone
      ->add_option("--keep", clone.keep,
                   "Do not clone this group; references to it stay as they are; repeatable")
      ->type_name("GROUP")
      ->allow_extra_args(false);
  cmdClone
      ->add_option("--uuid-seed", clone.uuidSeed,
                   "Make the new uuids from this seed (the same every run)")
      ->type_name("N");
  cmdClone
      ->add_option("-j,--jobs", clone.jobs,
                   "Parse this many C++ translation units at once (default: one per core; a "
                   "group's .cpp files are one unit where that cannot change their meaning)")
      ->type_name("N");
  cmdClone->add_option("GROUP", clone.groups, "Group name, or group file (*.scgxml)")->required();

  LintOptions lint;
  CLI::App* cmdLint = app.add_subcommand(
      "lint", "Check the C++ user code of groups (costly coordination phases, ...)");
  addPackagePath(*cmdLint, lint.paths);
  addDiagnostics(*cmdLint, lint.diagnostics, true);
  cmdLint
      ->add_option("-p", lint.buildDir,
                   "Build folder with compile_commands.json (default: the flags scc knows)")
      ->type_name("BUILD_DIR");
  cmdLint->add_option("GROUPFILE", lint.groupFiles, "Group files (*.scgxml)")->required();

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
    if (cmdRun->parsed()) return runRun(run);
    if (cmdDeploy->parsed()) return runDeploy(deploy);
    if (cmdGenerate->parsed()) return runGenerate(generate);
    if (cmdClone->parsed()) return runClone(clone);
    if (cmdLint->parsed()) return runLint(lint);
  } catch (const std::exception& e) {
    std::cerr << "scc: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitUsage;
}
