#pragma once
// The options of each subcommand, filled by the CLI11 front end (Main.cpp) and run by one
// file per subcommand. Each returns the process exit status (DESIGN.md).
#include <optional>
#include <string>
#include <vector>

namespace scc::cli {

enum ExitStatus : int {
  kExitOk = 0,
  kExitDiagnostics = 1,  // diagnostics with errors
  kExitUsage = 2,
  kExitRunFailed = 3,  // the statechart ran and ended in a failure
  kExitInternal = 4,
};

struct PackagePathOptions {
  std::vector<std::string> packagePath;  // --package-path, in order
  bool noDefaultPackagePath = false;     // --no-default-package-path
};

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

struct RunOptions {
  PackagePathOptions paths;
  DiagnosticOptions diagnostics;
  std::optional<std::string> profile;
  bool singleProcess = false;
  std::vector<std::string> inputs;  // NAME=JSON
  std::optional<std::string> trace;
  std::optional<std::string> result;
  std::optional<long> timeoutMs;
  std::vector<std::string> plugins;      // --plugin FILE
  std::vector<std::string> pluginPaths;  // --plugin-path DIR
  // A simulated robot (scc/cli/SimRun.h): --scene FILE.scene.json or --robot FILE.urdf.
  std::optional<std::string> scene;
  std::optional<std::string> robot;
  std::optional<std::string> simSpeed;   // N or "max"
  std::optional<std::string> simRecord;  // --sim-record FILE.csv (scc/cli/SimRecord.h)
  std::optional<std::string> scenario;   // --scenario FILE.scx (scc/cli/SimScenario.h)
  // --sim-offerers: with a simulated robot, the other groups run in offerers anyway and use
  // its components over Ice (served by this process).
  bool simOfferers = false;
  // Deployed offerers (scc deploy): found through this locator (IceGrid's registry) or the
  // Ice.Default.Locator of an Ice properties file, instead of started by scc run.
  std::optional<std::string> locator;    // --locator PROXY
  std::optional<std::string> iceConfig;  // --ice-config FILE
  // How long the top state's group waits for its components (its Proxies) over Ice.
  int componentTimeoutMs = 20000;
  std::string groupFile;
  std::string state;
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

}  // namespace scc::cli
