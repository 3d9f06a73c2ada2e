#include "scc/tooling/GroupRenamer.h"

#include <clang/AST/ASTConsumer.h>
#include <clang/AST/DeclCXX.h>
#include <clang/ASTMatchers/ASTMatchFinder.h>
#include <clang/ASTMatchers/ASTMatchers.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Lex/PPCallbacks.h>
#include <clang/Lex/Preprocessor.h>
#include <clang/Tooling/Refactoring/RecursiveSymbolVisitor.h>

#include <filesystem>
#include <map>
#include <vector>

#include "scc/tooling/RealPath.h"

namespace scc::tooling {
namespace {

namespace am = clang::ast_matchers;

// Adds an edit where the code spells `expected` at `loc`. A name formed inside a macro body is
// not the file's text to change: it is remembered for a warning (SCC3007) instead.
class Editor {
 public:
  Editor(const clang::SourceManager& sm, RenameResult& result) : sm_(sm), result_(result) {}

  void replace(clang::SourceLocation loc, llvm::StringRef expected, const std::string& text) {
    if (loc.isInvalid()) return;
    if (loc.isMacroID()) {
      if (!sm_.isMacroArgExpansion(loc)) {
        auto [file, offset] = place(sm_.getExpansionLoc(loc));
        if (!file.empty()) result_.inMacros.emplace(file, offset, expected.str());
        return;
      }
      loc = sm_.getSpellingLoc(loc);
    }
    auto [file, offset] = place(loc);
    if (file.empty()) return;
    bool invalid = false;
    llvm::StringRef buffer = sm_.getBufferData(sm_.getFileID(loc), &invalid);
    if (invalid || buffer.substr(offset, expected.size()) != expected) return;
    result_.edits[file].insert({offset, static_cast<unsigned>(expected.size()), text});
  }

  // The real path and offset of a file location, or "" when it is not a file to rewrite.
  std::pair<std::string, unsigned> place(clang::SourceLocation loc) {
    auto [fid, offset] = sm_.getDecomposedLoc(loc);
    const std::string& path = pathOf(fid);
    if (path.empty()) return {"", 0};
    return {path, offset};
  }

  // The real path of a file to rewrite, or "" (remembered: a file is asked for often).
  const std::string& pathOf(clang::FileID fid) {
    auto [it, added] = paths_.try_emplace(fid.getHashValue());
    if (!added) return it->second;
    auto entry = sm_.getFileEntryRefForID(fid);
    if (!entry) return it->second;
    std::string path = realPath(entry->getName().str());
    if (result_.files->contains(path)) it->second = std::move(path);
    return it->second;
  }

  // Whether a declaration beginning at `loc` is written in a file to rewrite.
  bool inFileToRewrite(clang::SourceLocation loc) {
    if (loc.isInvalid()) return false;
    return !pathOf(sm_.getFileID(sm_.getExpansionLoc(loc))).empty();
  }

  [[nodiscard]] const clang::SourceManager& sourceManager() const { return sm_; }

 private:
  const clang::SourceManager& sm_;
  RenameResult& result_;
  std::map<unsigned, std::string> paths_;  // by FileID
};

bool isTopLevel(const clang::NamespaceDecl* ns) {
  return ns->getIdentifier() != nullptr &&
         ns->getDeclContext()->getRedeclContext()->isTranslationUnit();
}

// The new name of a declaration, if the clone renames it: a group's top-level namespace, or a
// name beginning with a group's name declared in a group's namespace or at file scope (not a
// class of the same name in another namespace).
std::optional<std::string> newNameOf(const clang::NamedDecl* decl, const RenameRules& rules) {
  if (decl == nullptr) return std::nullopt;
  if (const auto* ctor = llvm::dyn_cast<clang::CXXConstructorDecl>(decl)) decl = ctor->getParent();
  if (const auto* ns = llvm::dyn_cast<clang::NamespaceDecl>(decl)) {
    return isTopLevel(ns) ? rules.namespaceName(ns->getName()) : std::nullopt;
  }
  if (decl->getIdentifier() == nullptr) return std::nullopt;
  const clang::DeclContext* context = decl->getDeclContext()->getRedeclContext();
  if (const auto* ns = llvm::dyn_cast<clang::NamespaceDecl>(context)) {
    if (!isTopLevel(ns) || !rules.namespaceName(ns->getName())) return std::nullopt;
  } else if (!context->isTranslationUnit()) {
    return std::nullopt;
  }
  return rules.prefixedName(decl->getName());
}

class SymbolFinder : public clang::tooling::RecursiveSymbolVisitor<SymbolFinder> {
 public:
  SymbolFinder(const clang::ASTContext& context, const RenameRules& rules, Editor& editor)
      : RecursiveSymbolVisitor(context.getSourceManager(), context.getLangOpts()),
        rules_(rules),
        editor_(editor) {}

  bool visitSymbolOccurrence(const clang::NamedDecl* decl,
                             llvm::ArrayRef<clang::SourceRange> ranges) {
    auto name = newNameOf(decl, rules_);
    if (!name || ranges.empty()) return true;
    if (const auto* ctor = llvm::dyn_cast<clang::CXXConstructorDecl>(decl))
      decl = ctor->getParent();
    editor_.replace(ranges.front().getBegin(), decl->getName(), *name);
    return true;
  }

 private:
  const RenameRules& rules_;
  Editor& editor_;
};

// What RecursiveSymbolVisitor does not visit as a symbol occurrence.
class ExtraFinder : public am::MatchFinder::MatchCallback {
 public:
  ExtraFinder(const RenameRules& rules, Editor& editor) : rules_(rules), editor_(editor) {}

  void addTo(am::MatchFinder& finder) {
    finder.addMatcher(am::usingDirectiveDecl().bind("using"), this);
    finder.addMatcher(am::namespaceAliasDecl().bind("alias"), this);
    finder.addMatcher(am::namespaceDecl().bind("namespace"), this);
    finder.addMatcher(am::stringLiteral().bind("string"), this);
  }

  void run(const am::MatchFinder::MatchResult& r) override {
    if (const auto* u = r.Nodes.getNodeAs<clang::UsingDirectiveDecl>("using")) {
      renameNamespaceAt(u->getNominatedNamespace(), u->getIdentLocation());
    } else if (const auto* a = r.Nodes.getNodeAs<clang::NamespaceAliasDecl>("alias")) {
      renameNamespaceAt(a->getNamespace(), a->getTargetNameLoc());
    } else if (const auto* ns = r.Nodes.getNodeAs<clang::NamespaceDecl>("namespace")) {
      closingComment(*ns);
    } else if (const auto* s = r.Nodes.getNodeAs<clang::StringLiteral>("string")) {
      registrationName(*s);
    }
  }

 private:
  void renameNamespaceAt(const clang::NamespaceDecl* ns, clang::SourceLocation loc) {
    if (ns == nullptr || !isTopLevel(ns)) return;
    if (auto name = rules_.namespaceName(ns->getName())) editor_.replace(loc, ns->getName(), *name);
  }

  // "}  // namespace HandGroup" belongs to the namespace it closes.
  void closingComment(const clang::NamespaceDecl& ns) {
    if (!isTopLevel(&ns)) return;
    auto name = rules_.namespaceName(ns.getName());
    clang::SourceLocation brace = ns.getRBraceLoc();
    if (!name || brace.isInvalid() || brace.isMacroID()) return;
    const clang::SourceManager& sm = editor_.sourceManager();
    bool invalid = false;
    llvm::StringRef rest = sm.getCharacterData(brace, &invalid);
    if (invalid) return;
    rest = rest.substr(
        1, rest.find('\n') == llvm::StringRef::npos ? llvm::StringRef::npos : rest.find('\n') - 1);
    std::size_t comment = rest.find("//");
    if (comment == llvm::StringRef::npos || !rest.substr(0, comment).trim().empty()) return;
    llvm::StringRef words = rest.substr(comment + 2).ltrim();
    if (!words.consume_front("namespace")) return;
    llvm::StringRef tail = words.ltrim();
    if (tail.trim() != ns.getName()) return;
    editor_.replace(brace.getLocWithOffset(static_cast<int>(rest.size() - tail.size() + 1)),
                    ns.getName(), *name);
  }

  // A string that is exactly a group's name or its offerer's is a name the code uses.
  void registrationName(const clang::StringLiteral& s) {
    if (!s.isOrdinary() || s.getNumConcatenated() != 1) return;
    auto name = rules_.stringLiteral(s.getString());
    if (!name) return;
    editor_.replace(s.getBeginLoc().getLocWithOffset(1), s.getString(), *name);
  }

  const RenameRules& rules_;
  Editor& editor_;
};

// #include paths to change, and which files to rewrite the parse entered.
class IncludeFinder : public clang::PPCallbacks {
 public:
  IncludeFinder(const RenameRules& rules, const clang::SourceManager& sm, RenameResult& result)
      : rules_(rules), sm_(sm), result_(result), editor_(sm, result) {}

  void FileChanged(clang::SourceLocation loc, FileChangeReason reason,
                   clang::SrcMgr::CharacteristicKind, clang::FileID) override {
    if (reason != EnterFile || loc.isInvalid()) return;
    const std::string& path = editor_.pathOf(sm_.getFileID(loc));
    if (!path.empty()) result_.entered.insert(path);
  }

  void InclusionDirective(clang::SourceLocation, const clang::Token&, llvm::StringRef fileName,
                          bool, clang::CharSourceRange range, clang::OptionalFileEntryRef,
                          llvm::StringRef, llvm::StringRef, const clang::Module*, bool,
                          clang::SrcMgr::CharacteristicKind) override {
    if (auto path = rules_.includePath(fileName))
      editor_.replace(range.getBegin().getLocWithOffset(1), fileName, *path);
  }

 private:
  const RenameRules& rules_;
  const clang::SourceManager& sm_;
  RenameResult& result_;
  Editor editor_;
};

class Consumer : public clang::ASTConsumer {
 public:
  Consumer(const RenameRules& rules, std::unique_ptr<Editor> editor)
      : rules_(rules), editor_(std::move(editor)) {}

  // Bodies of functions outside the files to rewrite (generated headers) cannot hold an
  // edit; Clang still parses those it may need (constexpr, deduced return types).
  bool shouldSkipFunctionBody(clang::Decl* d) override {
    return !editor_->inFileToRewrite(d->getLocation());
  }

  bool HandleTopLevelDecl(clang::DeclGroupRef group) override {
    for (clang::Decl* d : group) {
      if (editor_->inFileToRewrite(d->getBeginLoc())) scope_.push_back(d);
    }
    return true;
  }

  void HandleTranslationUnit(clang::ASTContext& context) override {
    // Both traversals below visit only these declarations (and what is inside them).
    context.setTraversalScope(scope_);
    SymbolFinder symbols(context, rules_, *editor_);
    symbols.TraverseDecl(context.getTranslationUnitDecl());
    am::MatchFinder finder;
    ExtraFinder extra(rules_, *editor_);
    extra.addTo(finder);
    finder.matchAST(context);
  }

 private:
  const RenameRules& rules_;
  std::unique_ptr<Editor> editor_;
  std::vector<clang::Decl*> scope_;  // the top-level declarations written in files to rewrite
};

class RenameAction : public clang::ASTFrontendAction {
 public:
  RenameAction(const RenameRules& rules, RenameResult& result) : rules_(rules), result_(result) {}

  // Lets the Consumer choose which function bodies to skip.
  bool BeginInvocation(clang::CompilerInstance& ci) override {
    ci.getFrontendOpts().SkipFunctionBodies = true;
    return true;
  }

  std::unique_ptr<clang::ASTConsumer> CreateASTConsumer(clang::CompilerInstance& ci,
                                                        llvm::StringRef) override {
    ci.getPreprocessor().addPPCallbacks(
        std::make_unique<IncludeFinder>(rules_, ci.getSourceManager(), result_));
    return std::make_unique<Consumer>(rules_,
                                      std::make_unique<Editor>(ci.getSourceManager(), result_));
  }

 private:
  const RenameRules& rules_;
  RenameResult& result_;
};

}  // namespace

std::unique_ptr<clang::FrontendAction> makeRenameAction(const RenameRules& rules,
                                                        RenameResult& result) {
  return std::make_unique<RenameAction>(rules, result);
}

}  // namespace scc::tooling
