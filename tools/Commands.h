#pragma once
// The options of each subcommand, filled by the CLI11 front end (Main.cpp) and run by one
// file per subcommand. Each returns the process exit status (scc(1), EXIT STATUS).
#include <optional>
#include <string>
#include <vector>

#include "scc/launch/RunOptions.h"
#include "scc/support/ExitStatus.h"

namespace scc::tools {

using resolve::PackagePathOptions;

struct DiagnosticOptions {
  std::string format = "text";  // text | json | sarif
  std::string color = "auto";   // auto | always | never
  bool noCaret = false;
  bool werror = false;
};

struct ValidateOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::optional<std::string> profile;
  std::string unresolved = "error";  // error | warn
  std::vector<std::string> inputs;   // PATH...
};
int runValidate(const ValidateOptions& options);

// scc run (RunCommand.cpp): the launcher's options and how diagnostics are printed.
struct RunOptions : launch::RunOptions {
  DiagnosticOptions diagnostics;
};
int runRun(const RunOptions& options);

// scc deploy (DeployCommand.cpp): an IceGrid application descriptor for a run's offerers.
struct DeployOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::optional<std::string> profile;
  std::vector<std::string> hosts;          // --host NODE=ADDRESS, in order
  std::vector<std::string> places;         // --place GROUP=NODE
  std::optional<std::string> defaultNode;  // --default-node NODE (default: the first host's)
  std::optional<std::string> output;       // -o FILE (default: standard output)
  bool force = false;                      // replace an existing FILE
  std::optional<std::string> application;  // default: the group's name
  std::optional<std::string> offerer;      // scc-offerer's path on the nodes
  bool includeTop = false;                 // also a server for GROUPFILE's own group
  std::vector<std::string> plugins;        // --plugin FILE, passed on
  std::vector<std::string> pluginPaths;    // --plugin-path DIR, passed on
  std::string groupFile;
};
int runDeploy(const DeployOptions& options);

struct GenerateOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::string outDir;
  std::optional<std::string> skeletons;  // write missing <State>.h/.cpp here
  std::optional<std::string> userCode;   // where <State>.h files are (default: the group's folder)
  std::optional<std::string> templates;  // template folder (default: scc's own)
  bool listOutputs = false;
  bool listInputs = false;
  std::optional<std::string>
      depfile;  // Makefile-style dependencies of the outputs, for build tools
  std::vector<std::string> groupFiles;
};
int runGenerate(const GenerateOptions& options);

struct FormatOptions {
  DiagnosticOptions diagnostics;
  bool check = false;
  std::vector<std::string> files;
};
int runFormat(const FormatOptions& options);

struct CloneOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::string prefix;
  std::optional<std::string> into;  // --into PACKAGEDIR
  bool dryRun = false;
  std::vector<std::string> keep;          // --keep GROUP: not cloned, references stay
  std::optional<unsigned long> uuidSeed;  // --uuid-seed: the same uuids every run (tests)
  unsigned jobs = 0;                      // -j: C++ files parsed at once (0: one per core)
  std::vector<std::string> groups;        // GROUP... (names or *.scgxml files)
};
int runClone(const CloneOptions& options);

struct LintOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::optional<std::string> buildDir;  // -p: where compile_commands.json is
  std::vector<std::string> groupFiles;
};
int runLint(const LintOptions& options);

// scc test (TestCommand.cpp): runs the tests of *.sctest.xml files, each as a scc run.
struct TestOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::optional<std::string> junit;      // --junit FILE.xml
  unsigned jobs = 0;                     // -j: tests at once (0: one per core)
  long timeoutMs = 60000;                // --timeout-ms: for tests without a timeoutMs
  long killAfterMs = 10000;              // --kill-after-ms: the hard deadline's margin
  std::vector<std::string> pluginPaths;  // --plugin-path DIR, passed on
  bool outputOnFailure = false;          // print a failed run's output
  std::vector<std::string> inputs;       // TEST.xml|DIR...
};
int runTest(const TestOptions& options);

// scc dot (DotCommand.cpp): Graphviz DOT of one state of a group, and its SVG.
struct DotOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::optional<std::string> output;  // -o FILE (default: standard output, unless --svg)
  std::optional<std::string> svg;     // --svg FILE: rendered with Graphviz
  bool params = false;                // mappings on edges, parameters in the states' labels
  std::optional<std::string> layout;  // editor | graphviz (default: editor where complete)
  std::string groupFile;
  std::optional<std::string> state;  // default: the group's first public state
};
int runDot(const DotOptions& options);

// scc monitor (MonitorCommand.cpp): the monitor's page replaying a run's trace.
struct MonitorOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::string listen = "127.0.0.1:0";  // --listen [HOST:]PORT
  std::string trace;                   // TRACE.jsonl (scc run --trace)
  std::string groupFile;
  std::optional<std::string> state;  // default: the trace's top state
};
int runMonitor(const MonitorOptions& options);

}  // namespace scc::tools
