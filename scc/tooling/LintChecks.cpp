#include "scc/tooling/LintChecks.h"

#include <clang/AST/ASTConsumer.h>
#include <clang/ASTMatchers/ASTMatchFinder.h>
#include <clang/ASTMatchers/ASTMatchers.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/FrontendAction.h>

#include <algorithm>
#include <set>

#include "scc/support/Files.h"
#include "scc/support/Text.h"
#include "scc/tooling/ClangRunner.h"

namespace scc::tooling {
namespace {

namespace am = clang::ast_matchers;
using am::MatchFinder;

// A for loop whose bound is an integer literal up to this is cheap enough for a coordination
// phase (a few commands to a handful of joints).
constexpr std::uint64_t kSmallBound = 64;

const auto kPhases = am::hasAnyName("onEnter", "onExit", "onBreak");

// Findings go to scc's engine at the file and line Clang saw; each file is loaded once.
class Reporter {
 public:
  Reporter(const LintJob& job, SourceManager& sources, DiagnosticEngine& diags)
      : job_(job), sources_(sources), diags_(diags) {}

  void report(Rule rule, const clang::SourceManager& sm, clang::SourceLocation loc,
              const std::string& message) {
    loc = sm.getExpansionLoc(loc);
    auto [fid, offset] = sm.getDecomposedLoc(loc);
    auto entry = sm.getFileEntryRefForID(fid);
    if (!entry) return;
    std::error_code ec;
    std::string path = std::filesystem::weakly_canonical(entry->getName().str(), ec).string();
    // Only the group's own code: not the generated headers, not scc's or the system's.
    if (!isWithin(job_.groupDir, path)) return;
    if (!seen_.insert({path, offset, static_cast<int>(rule)}).second)
      return;  // headers seen by several files
    auto it = files_.find(path);
    if (it == files_.end()) {
      std::string error;
      auto text = readFile(path, error);
      it = files_
               .emplace(path,
                        text ? sources_.addFile(path, std::move(*text)) : sources_.addPath(path))
               .first;
    }
    diags_.report(rule, sources_.locationOf(it->second, offset), message);
  }

  [[nodiscard]] const LintJob& job() const { return job_; }

 private:
  const LintJob& job_;
  SourceManager& sources_;
  DiagnosticEngine& diags_;
  std::map<std::string, FileId> files_;
  std::set<std::tuple<std::string, unsigned, int>> seen_;
};

std::string phaseOf(const MatchFinder::MatchResult& r) {
  const auto* m = r.Nodes.getNodeAs<clang::CXXMethodDecl>("phase");
  return m != nullptr ? m->getNameAsString() + "()" : std::string("a coordination phase");
}

// True for a user class of a generated <State>GeneratedBase<T> (which has in.get<X>() and so on).
bool hasGeneratedBase(const clang::CXXRecordDecl& record) {
  if (!record.hasDefinition()) return false;
  return !record.forallBases([](const clang::CXXRecordDecl* base) {
    return !llvm::StringRef(base->getName()).ends_with("GeneratedBase");
  });
}

bool hasSmallConstantBound(const clang::ForStmt& loop, const clang::ASTContext& context) {
  const auto* cond = llvm::dyn_cast_or_null<clang::BinaryOperator>(loop.getCond());
  if (cond == nullptr || !cond->isRelationalOp()) return false;
  for (const clang::Expr* side : {cond->getLHS(), cond->getRHS()}) {
    clang::Expr::EvalResult value;
    if (side->EvaluateAsInt(value, context) && value.Val.getInt().getZExtValue() <= kSmallBound)
      return true;
  }
  return false;
}

bool isLoop(const clang::Stmt& s) {
  return llvm::isa<clang::ForStmt, clang::WhileStmt, clang::DoStmt, clang::CXXForRangeStmt>(s);
}

bool containsLoop(const clang::Stmt* s) {
  if (s == nullptr) return false;
  for (const clang::Stmt* child : s->children()) {
    if (child != nullptr && (isLoop(*child) || containsLoop(child))) return true;
  }
  return false;
}

// A loop that ends after a few steps whatever it does: a counted loop with a small constant
// bound, or one pass over a container without a loop inside (the joints of a command, the
// entries of a parameter: as long as the data the state already holds, never a wait).
bool isShortLoop(const clang::Stmt& loop, const clang::ASTContext& context) {
  if (const auto* f = llvm::dyn_cast<clang::ForStmt>(&loop))
    return hasSmallConstantBound(*f, context);
  if (const auto* r = llvm::dyn_cast<clang::CXXForRangeStmt>(&loop))
    return !containsLoop(r->getBody());
  return false;
}

class Checks : public MatchFinder::MatchCallback {
 public:
  explicit Checks(Reporter& reporter) : reporter_(reporter) {}

  void addTo(MatchFinder& finder) {
    auto stateClass = am::cxxRecordDecl(am::isDerivedFrom("::scc::runtime::UserState"));
    auto inPhase =
        am::hasAncestor(am::cxxMethodDecl(kPhases, am::ofClass(stateClass)).bind("phase"));
    auto inRun =
        am::hasAncestor(am::cxxMethodDecl(am::hasName("run"), am::ofClass(stateClass)).bind("run"));
    auto loop =
        am::stmt(am::anyOf(am::forStmt(), am::whileStmt(), am::doStmt(), am::cxxForRangeStmt()));
    finder.addMatcher(am::stmt(loop, inPhase).bind("costlyLoop"), this);
    finder.addMatcher(
        am::callExpr(am::callee(am::functionDecl(am::hasAnyName(
                         "::std::this_thread::sleep_for", "::std::this_thread::sleep_until",
                         "::sleep", "::usleep", "::nanosleep"))),
                     inPhase)
            .bind("sleep"),
        this);
    finder.addMatcher(
        am::callExpr(
            am::anyOf(
                am::callee(am::cxxMethodDecl(
                    am::hasAnyName("join", "wait", "wait_for", "wait_until", "get"),
                    am::ofClass(am::hasAnyName("::std::thread", "::std::jthread", "::std::future",
                                               "::std::shared_future", "::std::condition_variable",
                                               "::std::condition_variable_any")))),
                am::callee(am::functionDecl(am::hasAnyName("::waitpid", "::wait", "::system")))),
            inPhase)
            .bind("blocking"),
        this);
    finder.addMatcher(
        am::expr(am::anyOf(
                     // std::ifstream is a typedef of a basic_ifstream specialisation.
                     am::cxxConstructExpr(am::hasType(am::hasUnqualifiedDesugaredType(
                         am::recordType(am::hasDeclaration(am::cxxRecordDecl(
                             am::hasAnyName("::std::basic_ifstream", "::std::basic_ofstream",
                                            "::std::basic_fstream"))))))),
                     am::callExpr(am::callee(am::functionDecl(am::hasAnyName(
                         "::fopen", "::open", "::read", "::write", "::socket", "::connect",
                         "::accept", "::recv", "::send", "::getaddrinfo"))))),
                 inPhase)
            .bind("io"),
        this);
    finder.addMatcher(
        am::cxxMemberCallExpr(am::callee(am::cxxMethodDecl(am::matchesName(
                                  "::(waitFor[A-Za-z]*|waitUntil[A-Za-z]*|[A-Za-z]*AndWait)$"))),
                              inPhase)
            .bind("motion"),
        this);
    auto checksStop = am::hasDescendant(
        am::callExpr(am::callee(am::functionDecl(am::hasName("isRunningTaskStopped")))));
    finder.addMatcher(am::stmt(loop, inRun, am::unless(checksStop)).bind("unstoppable"), this);
    finder.addMatcher(
        am::cxxMemberCallExpr(
            am::callee(
                am::cxxMethodDecl(am::hasAnyName("getInput", "getLocal", "setLocal", "getOutput",
                                                 "setOutput", "isInputParameterSet",
                                                 "isLocalParameterSet", "isOutputParameterSet"),
                                  am::ofClass(am::hasName("::scc::runtime::UserState")))
                    .bind("accessor")),
            // The literal reaches the std::string_view parameter through its constructor.
            am::hasArgument(
                0, am::expr(am::anyOf(am::ignoringParenImpCasts(am::stringLiteral().bind("name")),
                                      am::hasDescendant(am::stringLiteral().bind("name"))))),
            am::hasAncestor(am::cxxMethodDecl(am::ofClass(stateClass.bind("state")))))
            .bind("byString"),
        this);
  }

  void run(const MatchFinder::MatchResult& r) override {
    const clang::SourceManager& sm = *r.SourceManager;
    if (const auto* s = r.Nodes.getNodeAs<clang::Stmt>("costlyLoop")) {
      if (isShortLoop(*s, *r.Context)) return;
      reporter_.report(Rule::LintCostlyLoop, sm, s->getBeginLoc(),
                       "loop in " + phaseOf(r) +
                           " without a small constant bound; coordination phases must return at "
                           "once (move the work "
                           "to run())");
    } else if (const auto* c = r.Nodes.getNodeAs<clang::Expr>("sleep")) {
      reporter_.report(Rule::LintSleep, sm, c->getBeginLoc(),
                       phaseOf(r) + " sleeps; use a Timeout or the SccUtility Wait state instead");
    } else if (const auto* b = r.Nodes.getNodeAs<clang::Expr>("blocking")) {
      reporter_.report(
          Rule::LintBlockingWait, sm, b->getBeginLoc(),
          phaseOf(r) + " blocks until another thread or process is done; do it in run()");
    } else if (const auto* io = r.Nodes.getNodeAs<clang::Expr>("io")) {
      reporter_.report(
          Rule::LintIo, sm, io->getBeginLoc(),
          phaseOf(r) + " does file or network I/O, which may take long; do it in run()");
    } else if (const auto* m = r.Nodes.getNodeAs<clang::CXXMemberCallExpr>("motion")) {
      reporter_.report(
          Rule::LintWaitForMotion, sm, m->getExprLoc(),
          phaseOf(r) +
              " waits for a motion to finish; send the command and react to the unit's event "
              "or a condition instead");
    } else if (const auto* u = r.Nodes.getNodeAs<clang::Stmt>("unstoppable")) {
      if (isShortLoop(*u, *r.Context)) return;
      reporter_.report(Rule::LintRunUnstoppable, sm, u->getBeginLoc(),
                       "loop in run() never checks isRunningTaskStopped(): the state cannot be "
                       "left while it runs");
    } else if (r.Nodes.getNodeAs<clang::CXXMemberCallExpr>("byString") != nullptr) {
      parameterByString(r);
    }
  }

 private:
  void parameterByString(const MatchFinder::MatchResult& r) {
    const auto* name = r.Nodes.getNodeAs<clang::StringLiteral>("name");
    const auto* accessor = r.Nodes.getNodeAs<clang::CXXMethodDecl>("accessor");
    const auto* state = r.Nodes.getNodeAs<clang::CXXRecordDecl>("state");
    const LintState* xml = nullptr;
    for (const LintState& s : reporter_.job().states) {
      if (s.name == state->getName()) xml = &s;
    }
    if (xml == nullptr || !name->isOrdinary()) return;
    std::string method = accessor->getNameAsString();
    std::string param = name->getString().str();
    const std::vector<std::string>* list = &xml->inputs;
    std::string kind = "input", object = "in";
    if (method.find("Local") != std::string::npos)
      list = &xml->locals, kind = "local parameter", object = "local";
    if (method.find("Output") != std::string::npos)
      list = &xml->outputs, kind = "output", object = "out";
    const clang::SourceManager& sm = *r.SourceManager;
    if (std::find(list->begin(), list->end(), param) == list->end()) {
      reporter_.report(Rule::LintParameterUnknown, sm, name->getBeginLoc(),
                       "state '" + xml->name + "' has no " + kind + " '" + param + "' in its XML" +
                           didYouMean(param, *list));
      return;
    }
    // Code written against the plain UserState API has no generated accessor to use instead.
    if (!hasGeneratedBase(*state)) return;
    std::string prefix =
        method.rfind("set", 0) == 0 ? "set" : (method.rfind("is", 0) == 0 ? "is" : "get");
    std::string typed = object + "." + prefix + param + (prefix == "is" ? "Set" : "") + "()";
    reporter_.report(Rule::LintParameterByString, sm, name->getBeginLoc(),
                     method + "(\"" + param + "\") looks the " + kind +
                         " up by name at run time; use the generated " + typed +
                         ", which the compiler checks");
  }

  Reporter& reporter_;
};

class LintAction : public clang::ASTFrontendAction {
 public:
  explicit LintAction(Reporter& reporter) : checks_(reporter) { checks_.addTo(finder_); }
  std::unique_ptr<clang::ASTConsumer> CreateASTConsumer(clang::CompilerInstance&,
                                                        llvm::StringRef) override {
    return finder_.newASTConsumer();
  }

 private:
  Checks checks_;
  MatchFinder finder_;
};

}  // namespace

void lintGroup(const LintJob& job, SourceManager& sources, DiagnosticEngine& diags) {
  Reporter reporter(job, sources, diags);
  RunSpec spec{job.files, job.compileArgs, job.compileCommandsDir};
  runOnFiles(
      spec, [&] { return std::make_unique<LintAction>(reporter); }, Rule::LintCodeUnparsable,
      sources, diags);
}

}  // namespace scc::tooling
