// The scc command line: CLI11 lives in this file only (it is slow to compile). Each subcommand
// fills its options struct (Commands.h) and is run by its own file.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "tools/Commands.h"

#ifdef SCC_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace {

using namespace scc;
using namespace scc::tools;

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

// CLI11's PositiveNumber names its range with DBL_MAX written out (309 digits).
CLI::Validator positiveMilliseconds() {
  return CLI::Validator(
      [](const std::string& text) {
        long ms = 0;
        return CLI::detail::lexical_cast(text, ms) && ms > 0
                   ? std::string()
                   : "must be a whole number of milliseconds above 0, got " + text;
      },
      "N > 0");
}

CLI::App* addValidate(CLI::App& scc, ValidateOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "validate", "Check statechart groups against the schema and the rules of the format");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, true);
  cmd->add_option("--profile", o.profile,
                  "Check defaults and required inputs for this profile only")
      ->type_name("PROFILE");
  cmd->add_option("--unresolved", o.unresolved,
                  "Severity of a RemoteState whose group is not on the package path: error or warn")
      ->check(CLI::IsMember({"error", "warn"}))
      ->type_name("SEVERITY");
  cmd->add_option("PATH", o.inputs, "Group file (*.scgxml), package folder or folder to search")
      ->required();
  return cmd;
}

CLI::App* addRun(CLI::App& scc, RunOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "run", "Execute a state of a group as the top-level state (validates first)");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, true);
  cmd->add_option("--profile", o.profile, "Profile for defaults and configuration (default: Root)")
      ->type_name("PROFILE");
  cmd->add_flag("--single-process", o.singleProcess,
                "Run every group in this process; by default every group but the top state's "
                "runs in its own scc-offerer process");
  cmd->add_option("--input,-i", o.inputs,
                  "Input of the top state, as JSON (5, \"text\", {\"x\":1,...}, [..]); repeatable")
      ->type_name("NAME=JSON")
      ->allow_extra_args(false);
  cmd->add_option("--trace", o.trace,
                  "Write every event, state entry/exit and transition as JSON lines")
      ->type_name("FILE.jsonl");
  cmd->add_option("--result", o.result, "Write the end state, outputs and duration as JSON")
      ->type_name("FILE.json");
  cmd->add_option("--monitor", o.monitor,
                  "Serve a live view of the run (active states, transitions, values, events) at "
                  "http://HOST:PORT/; HOST is 127.0.0.1 unless given, PORT 0 picks a free one")
      ->type_name("[HOST:]PORT");
  CLI::Option* monitorOption = cmd->get_option("--monitor");
  cmd->add_flag("--monitor-wait", o.monitorWait,
                "With --monitor, start the chart only once a page shows it (at most 60 s)")
      ->needs(monitorOption);
  cmd->add_option("--break", o.breaks,
                  "Pause before entering these states (a path such as Top/Sub, or a name); "
                  "Enter goes on, s and Enter steps to the next state; repeatable")
      ->type_name("STATE[,STATE...]")
      ->allow_extra_args(false);
  cmd->add_option("--timeout-ms", o.timeoutMs,
                  "Stop the run (onBreak) after N milliseconds; exit 3")
      ->type_name("N")
      ->check(positiveMilliseconds());
  cmd->add_option("--plugin", o.plugins, "Load this group plugin (lib<Group>Plugin.so); repeatable")
      ->type_name("FILE")
      ->allow_extra_args(false);
  cmd->add_option("--plugin-path", o.pluginPaths, "Folder searched for group plugins; repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);
  // Simulated robots (scc/sim/, see scc-run(1) "SIMULATED ROBOTS").
  cmd->add_option("--scene", o.scene,
                  "Simulate this scene (robot, tables, objects) and offer its robot's components")
      ->type_name("FILE.scene.json");
  cmd->add_option("--robot", o.robot, "Simulate this robot alone (its side file next to it)")
      ->type_name("FILE.urdf");
  cmd->add_option("--sim-speed", o.simSpeed, "Simulated time per wall time: N (default 1) or max")
      ->type_name("N|max");
  cmd->add_option("--sim-record", o.simRecord,
                  "Write the robot's joint angles every 10 ms of simulated time to FILE (CSV)")
      ->type_name("FILE.csv");
  cmd->add_option("--scenario", o.scenario,
                  "Offer only the simulated components this ArmarX scenario lists (its "
                  "applications); its KinematicUnitSimulation config may name the robot")
      ->type_name("FILE.scx");
  cmd->add_flag("--sim-offerers", o.simOfferers,
                "With a simulated robot, run every group but the top state's in its own "
                "scc-offerer anyway; they use the robot's components over Ice (served here)");
  cmd->add_option("--locator", o.locator,
                  "Use the offerers deployed with scc deploy, found through this IceGrid locator "
                  "(\"IceGrid/Locator:tcp -h HOST -p 4061\"), instead of starting them")
      ->type_name("PROXY");
  cmd->add_option("--ice-config", o.iceConfig,
                  "Ice properties for the deployed offerers (Ice.Default.Locator, ...)")
      ->type_name("FILE");
  cmd->add_option("--component-timeout-ms", o.componentTimeoutMs,
                  "Without a simulated robot, how long the top state's group waits for the "
                  "components its Proxies name (Ice objects found through the locator)")
      ->capture_default_str()
      ->type_name("MS");
  cmd->add_option("GROUPFILE", o.groupFile, "The group file (*.scgxml)")->required();
  cmd->add_option("STATE", o.state, "The state to run")->required();
  return cmd;
}

CLI::App* addDeploy(CLI::App& scc, DeployOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "deploy",
      "Write an IceGrid application descriptor: one scc-offerer server per group a statechart "
      "uses, on the hosts named");
  cmd->footer(
      "Example: scc deploy --host a=10.0.0.1 --host b=10.0.0.2 --place ArmGroup=b -o app.xml "
      "Main.scgxml\nthen: icegridadmin -e 'application add app.xml'; scc run --locator "
      "'IceGrid/Locator:tcp -h 10.0.0.1 -p 4061' Main.scgxml STATE. See scc-deploy(1).");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, true);
  cmd->add_option("--profile", o.profile, "Profile the offerers run with (default: Root)")
      ->type_name("PROFILE");
  cmd->add_option("--host", o.hosts,
                  "An IceGrid node and the address its offerers listen on; repeatable")
      ->type_name("NODE=ADDRESS")
      ->allow_extra_args(false)
      ->required();
  cmd->add_option("--place", o.places, "Run the offerer of GROUP on NODE; repeatable")
      ->type_name("GROUP=NODE")
      ->allow_extra_args(false);
  cmd->add_option("--default-node", o.defaultNode,
                  "Node of the groups not --placed (default: the first --host)")
      ->type_name("NODE");
  cmd->add_option("-o,--output", o.output,
                  "Write the descriptor here (default: standard output); an existing file only "
                  "with --force")
      ->type_name("FILE");
  cmd->add_flag("--force", o.force, "Replace an existing output file");
  cmd->add_option("--application", o.application,
                  "IceGrid application name (default: the group's name)")
      ->type_name("NAME");
  cmd->add_option("--offerer", o.offerer,
                  "Path of scc-offerer on the nodes (default: the one next to this scc)")
      ->type_name("PATH");
  cmd->add_flag("--include-top", o.includeTop,
                "Also deploy the offerer of GROUPFILE's own group (scc run runs it itself)");
  cmd->add_option("--plugin", o.plugins, "Group plugin every offerer loads; repeatable")
      ->type_name("FILE")
      ->allow_extra_args(false);
  cmd->add_option("--plugin-path", o.pluginPaths,
                  "Folder the offerers search for group plugins; repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);
  cmd->add_option("GROUPFILE", o.groupFile,
                  "The group file (*.scgxml) of the statechart's top state")
      ->required();
  return cmd;
}

CLI::App* addGenerate(CLI::App& scc, GenerateOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "generate", "Write typed C++ wrappers, the plugin entry and user-code skeletons");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, true);
  cmd->add_option("-o,--output", o.outDir,
                  "Folder for the generated files (one subfolder per group)")
      ->type_name("OUTDIR")
      ->required();
  cmd->add_option("--skeletons", o.skeletons,
                  "Write <State>.h/.cpp here for the states that have none; existing files are "
                  "never touched")
      ->type_name("SRCDIR");
  cmd->add_option("--user-code", o.userCode,
                  "Where the states' <State>.h files are (default: the group's folder)")
      ->type_name("DIR");
  cmd->add_option("--templates", o.templates, "Mustache templates to use instead of scc's own")
      ->type_name("DIR");
  cmd->add_flag("--list-outputs", o.listOutputs,
                "Print the files that would be generated; write nothing");
  cmd->add_flag("--list-inputs", o.listInputs,
                "Print the XML files the generated code depends on; write nothing");
  cmd->add_option(
         "--depfile", o.depfile,
         "Also write the XML files the outputs depend on, as a Makefile rule (for CMake/Ninja)")
      ->type_name("FILE");
  cmd->add_option("GROUPFILE", o.groupFiles, "Group files (*.scgxml)")->required();
  return cmd;
}

CLI::App* addFormat(CLI::App& scc, FormatOptions& o) {
  CLI::App* cmd =
      scc.add_subcommand("format", "Rewrite statechart files in canonical (editor) form");
  addDiagnostics(*cmd, o.diagnostics, false);
  cmd->add_flag("--check", o.check,
                "Change nothing; report the files that are not canonical (exit 1)");
  cmd->add_option("FILE", o.files, "State (*.xml), group (*.scgxml) or profiles file")->required();
  return cmd;
}

CLI::App* addClone(CLI::App& scc, CloneOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "clone",
      "Copy groups, and the groups they use, under a prefix for another robot (C++ code included)");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, true);
  cmd->add_option("--prefix", o.prefix,
                  "The clones are named <PREFIX><Group>; a <PREFIX><Group> that exists is reused")
      ->type_name("PREFIX")
      ->required();
  cmd->add_option("--into", o.into,
                  "Package folder the clones go to "
                  "(<PACKAGEDIR>/source/<Package>/statecharts/<Group>); default: "
                  "beside each original")
      ->type_name("PACKAGEDIR");
  cmd->add_flag("--dry-run", o.dryRun,
                "Print the plan and the files that would be written; write nothing");
  cmd->add_option("--keep", o.keep,
                  "Do not clone this group; references to it stay as they are; repeatable")
      ->type_name("GROUP")
      ->allow_extra_args(false);
  cmd->add_option("--uuid-seed", o.uuidSeed,
                  "Make the new uuids from this seed (the same every run)")
      ->type_name("N");
  cmd->add_option("-j,--jobs", o.jobs,
                  "Parse this many C++ translation units at once (default: one per core; a "
                  "group's .cpp files are one unit where that cannot change their meaning)")
      ->type_name("N");
  cmd->add_option("GROUP", o.groups, "Group name, or group file (*.scgxml)")->required();
  return cmd;
}

CLI::App* addLint(CLI::App& scc, LintOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "lint", "Check the C++ user code of groups (costly coordination phases, ...)");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, true);
  cmd->add_option("-p", o.buildDir,
                  "Build folder with compile_commands.json (default: the flags scc knows)")
      ->type_name("BUILD_DIR");
  cmd->add_option("GROUPFILE", o.groupFiles, "Group files (*.scgxml)")->required();
  return cmd;
}

CLI::App* addTest(CLI::App& scc, TestOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "test",
      "Run statechart tests (*.sctest.xml): each test a scc run of its own, checked "
      "against what it expects");
  cmd->footer(
      "Example: scc test --junit report.xml examples\nruns every *.sctest.xml under examples/; "
      "exit 0 when all passed, 3 when one failed. Test files: scc-format(5), TEST FILES; see "
      "scc-test(1).");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, false);
  cmd->add_option("--junit", o.junit,
                  "Also write a JUnit XML report (testsuite per file, testcase per test)")
      ->type_name("FILE.xml");
  cmd->add_option("-j,--jobs", o.jobs, "Run this many tests at once (default: one per core)")
      ->type_name("N")
      ->check(CLI::Range(1U, 1024U));
  cmd->add_option("--timeout-ms", o.timeoutMs,
                  "Timeout of the tests that have no timeoutMs of their own")
      ->type_name("N")
      ->capture_default_str()
      ->check(positiveMilliseconds());
  cmd->add_option("--kill-after-ms", o.killAfterMs,
                  "Kill a run this long after its timeout if it has not ended by itself")
      ->type_name("N")
      ->capture_default_str()
      ->check(positiveMilliseconds());
  cmd->add_option("--plugin-path", o.pluginPaths,
                  "Folder searched for group plugins, passed to every run; repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);
  cmd->add_flag("--output-on-failure", o.outputOnFailure,
                "Print the command line and the output of each failed run");
  cmd->add_option("TEST", o.inputs, "Test file (*.sctest.xml), or folder searched for them")
      ->required();
  return cmd;
}

CLI::App* addMonitor(CLI::App& scc, MonitorOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "monitor", "Replay a run's trace (scc run --trace) in the monitor's page, at any speed");
  cmd->footer(
      "Example: scc monitor run.jsonl CounterLoopGroup.scgxml\nthen open the URL it prints. "
      "See scc-monitor(1).");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, false);
  cmd->add_option("--listen", o.listen,
                  "Serve the page at http://HOST:PORT/ (HOST 127.0.0.1 unless given; PORT 0 "
                  "picks a free one)")
      ->capture_default_str()
      ->type_name("[HOST:]PORT");
  cmd->add_option("TRACE", o.trace, "The trace (JSON lines) of scc run --trace")->required();
  cmd->add_option("GROUPFILE", o.groupFile, "The group file (*.scgxml) of the run")->required();
  cmd->add_option("STATE", o.state, "The run's top state (default: the trace's)");
  return cmd;
}

CLI::App* addDot(CLI::App& scc, DotOptions& o) {
  CLI::App* cmd = scc.add_subcommand(
      "dot",
      "Write a picture of a state as Graphviz DOT (nested states, events, mappings), or SVG");
  cmd->footer(
      "Example: scc dot --svg CountTo.svg CounterLoopGroup.scgxml CountTo\nwith the editor's "
      "layout where every substate has one (neato -n), else Graphviz's (dot). See scc-dot(1).");
  addPackagePath(*cmd, o.paths);
  addDiagnostics(*cmd, o.diagnostics, true);
  cmd->add_option("-o,--output", o.output,
                  "Write the DOT here (default: standard output, unless --svg is given)")
      ->type_name("FILE");
  cmd->add_option("--svg", o.svg,
                  "Render the picture to this SVG file with Graphviz (dot, or neato -n for the "
                  "editor's layout)")
      ->type_name("FILE");
  cmd->add_flag("--params", o.params,
                "Show the parameter mappings on the edges and the states' inputs and outputs");
  cmd->add_option("--layout", o.layout,
                  "editor: the positions saved by the ArmarX editor (the default when every "
                  "substate has them); graphviz: let dot lay it out")
      ->check(CLI::IsMember({"editor", "graphviz"}))
      ->type_name("LAYOUT");
  cmd->add_option("GROUPFILE", o.groupFile, "The group file (*.scgxml)")->required();
  cmd->add_option("STATE", o.state, "The state to draw (default: the group's first public state)");
  return cmd;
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
      "scc - a toolchain for ArmarX statecharts: validate, generate, clone, run, test and draw "
      "statechart groups.\n"
      "See scc(1) and scc-<command>(1).",
      "scc"};
  app.set_version_flag("--version", std::string("scc ") + SCC_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  ValidateOptions validate;
  RunOptions run;
  DeployOptions deploy;
  GenerateOptions generate;
  FormatOptions format;
  CloneOptions clone;
  LintOptions lint;
  TestOptions test;
  DotOptions dot;
  MonitorOptions monitor;
  CLI::App* cmdValidate = addValidate(app, validate);
  CLI::App* cmdRun = addRun(app, run);
  CLI::App* cmdDeploy = addDeploy(app, deploy);
  CLI::App* cmdGenerate = addGenerate(app, generate);
  CLI::App* cmdFormat = addFormat(app, format);
  CLI::App* cmdClone = addClone(app, clone);
  CLI::App* cmdLint = addLint(app, lint);
  CLI::App* cmdTest = addTest(app, test);
  CLI::App* cmdDot = addDot(app, dot);
  CLI::App* cmdMonitor = addMonitor(app, monitor);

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
    if (cmdTest->parsed()) return runTest(test);
    if (cmdDot->parsed()) return runDot(dot);
    if (cmdMonitor->parsed()) return runMonitor(monitor);
  } catch (const std::exception& e) {
    std::cerr << "scc: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitUsage;
}
