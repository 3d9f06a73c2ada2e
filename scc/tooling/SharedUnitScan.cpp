#include "scc/tooling/SharedUnitScan.h"

#include <clang/Basic/LangOptions.h>
#include <clang/Lex/Lexer.h>

#include <map>
#include <set>
#include <string>

#include "scc/support/Files.h"

// The rule. In one translation unit, a file sees what the files before it declared and
// defined. Clone's rewriting changes a token only for what it names (a group's namespace, a
// name that begins with a group's name, declared in a group's namespace or at file scope), so
// a file keeps its edits unless an earlier file changes what its tokens are or which
// declaration a name finds. A file may therefore share the unit only if neither it nor a
// header of the group that it includes (transitively, by file name):
//  - has a preprocessor directive other than #include and #pragma once (a header may have an
//    include guard): a macro or a condition would reach the files after it;
//  - opens a namespace other than a renamed group's (anonymous, nested or another one) or
//    writes a namespace alias at namespace scope: a declaration there could hide, for a later
//    file, a declaration that is not renamed;
//  - writes `using` at namespace scope, other than `using namespace` of a renamed group: it
//    would bring other names into the later files' lookups.
// What is left can only add declarations to a renamed group's namespace or to file scope,
// where a name that begins with a group's name is renamed whichever declaration it finds.
// (Not covered: argument-dependent lookup that would prefer, in the unit, a function named
// after the group over one of another namespace; a unit with any error is parsed file by file.)
// (An include guard's macro does reach the later files: a name like HAND_GROUP_HELPER_H
// is not one a state's code uses.) Headers outside the group (the runtime, the generated ones, the
// standard library) are the same for every file and are trusted not to differ in meaning.

namespace scc::tooling {
namespace fs = std::filesystem;

namespace {

struct Token {
  clang::tok::TokenKind kind;
  llvm::StringRef text;  // raw identifiers and keywords only
};

struct Directive {
  std::string name;
  std::string rest;  // the rest of its line, trimmed
};

struct FileScan {
  std::vector<Token> tokens;  // outside directives
  std::vector<Directive> directives;
  std::vector<std::string> includes;  // file names of #include "..." and <...>
};

FileScan lexFile(llvm::StringRef text) {
  clang::LangOptions lang;
  lang.CPlusPlus = lang.CPlusPlus11 = lang.CPlusPlus14 = lang.CPlusPlus17 = true;
  lang.CPlusPlus20 = true;
  clang::Lexer lexer(clang::SourceLocation(), lang, text.begin(), text.begin(), text.end());
  FileScan out;
  clang::Token tok;
  auto next = [&] { lexer.LexFromRawLexer(tok); };  // eof once the text is used up
  next();
  while (tok.isNot(clang::tok::eof)) {
    if (!tok.is(clang::tok::hash) || !tok.isAtStartOfLine()) {
      out.tokens.push_back({tok.getKind(), tok.is(clang::tok::raw_identifier)
                                               ? tok.getRawIdentifier()
                                               : llvm::StringRef()});
      next();
      continue;
    }
    next();
    Directive d;
    if (tok.is(clang::tok::raw_identifier) && !tok.isAtStartOfLine()) {
      d.name = tok.getRawIdentifier().str();
      llvm::StringRef rest(lexer.getBufferLocation(),
                           static_cast<std::size_t>(text.end() - lexer.getBufferLocation()));
      d.rest = rest.substr(0, rest.find('\n')).trim().str();
      next();
    }
    while (tok.isNot(clang::tok::eof) && !tok.isAtStartOfLine())
      next();
    if (d.name == "include" || d.name == "include_next" || d.name == "import") {
      std::size_t open = d.rest.find_first_of("\"<");
      std::size_t close = open == std::string::npos ? open : d.rest.find_first_of("\">", open + 1);
      if (close != std::string::npos) {
        out.includes.push_back(
            fs::path(d.rest.substr(open + 1, close - open - 1)).filename().string());
      }
    }
    out.directives.push_back(std::move(d));
  }
  return out;
}

// Only #include, #pragma once and, in a header, an include guard (#ifndef N, #define N first,
// #endif last).
bool directivesKeepToThemselves(const std::vector<Directive>& directives, bool header) {
  std::vector<const Directive*> others;
  for (const Directive& d : directives) {
    bool include = d.name == "include" || d.name == "include_next" || d.name == "import";
    if (!include && !(d.name == "pragma" && d.rest == "once")) others.push_back(&d);
  }
  if (others.empty()) return true;
  return header && others.size() == 3 && others[0]->name == "ifndef" &&
         others[1]->name == "define" && others[1]->rest == others[0]->rest &&
         others[2]->name == "endif" && others[0] + 1 == others[1] &&
         others[2] == &directives.back();
}

bool isIdentifier(const Token& t, llvm::StringRef text) {
  return t.kind == clang::tok::raw_identifier && t.text == text;
}

// The namespace-scope rules above, with a stack of the braces the file opened.
class ScopeChecker {
 public:
  ScopeChecker(const std::vector<Token>& tokens, const RenameRules& rules)
      : t_(tokens), rules_(rules) {}

  bool ok() {
    for (i_ = 0; i_ < t_.size(); ++i_) {
      const Token& tok = t_[i_];
      if (tok.kind == clang::tok::l_brace) {
        braces_.push_back(false);
        otherBraces_ += 1;
      } else if (tok.kind == clang::tok::r_brace) {
        if (braces_.empty()) return false;
        if (!braces_.back()) otherBraces_ -= 1;
        braces_.pop_back();
      } else if (otherBraces_ == 0 && !namespaceScopeTokenOk()) {
        return false;
      }
    }
    return braces_.empty();
  }

 private:
  // At namespace scope: `namespace G {`, `extern "C" {`, `using namespace G;`.
  bool namespaceScopeTokenOk() {
    if (isIdentifier(t_[i_], "namespace")) {
      if (!groupName(i_ + 1) || !is(i_ + 2, clang::tok::l_brace)) return false;
      i_ += 2;
      braces_.push_back(true);
    } else if (isIdentifier(t_[i_], "extern") && is(i_ + 1, clang::tok::string_literal) &&
               is(i_ + 2, clang::tok::l_brace)) {
      i_ += 2;
      braces_.push_back(true);
    } else if (isIdentifier(t_[i_], "using")) {
      std::size_t at = i_ + 2;
      if (is(at, clang::tok::coloncolon)) at += 1;
      if (!(i_ + 1 < t_.size() && isIdentifier(t_[i_ + 1], "namespace")) || !groupName(at) ||
          !is(at + 1, clang::tok::semi))
        return false;
      i_ = at + 1;
    }
    return true;
  }

  [[nodiscard]] bool is(std::size_t at, clang::tok::TokenKind kind) const {
    return at < t_.size() && t_[at].kind == kind;
  }

  [[nodiscard]] bool groupName(std::size_t at) const {
    return at < t_.size() && t_[at].kind == clang::tok::raw_identifier &&
           rules_.namespaceName(std::string_view(t_[at].text.data(), t_[at].text.size()));
  }

  const std::vector<Token>& t_;
  const RenameRules& rules_;
  std::size_t i_ = 0;
  std::vector<bool> braces_;  // true: a namespace's or a linkage block's
  int otherBraces_ = 0;       // braces_ that are not
};

}  // namespace

std::vector<bool> filesThatMayShareUnit(const std::vector<fs::path>& files,
                                        const RenameRules& rules) {
  std::vector<bool> ok(files.size(), false);
  std::vector<std::vector<std::string>> includes(files.size());
  std::map<std::string, bool> headerOk;  // by file name; false if any header of that name is not
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string error;
    auto text = readFile(files[i], error);
    if (!text) continue;  // its parse on its own reports it
    FileScan scan = lexFile(*text);
    bool header = isHeaderFile(files[i]);
    ok[i] = directivesKeepToThemselves(scan.directives, header) &&
            ScopeChecker(scan.tokens, rules).ok();
    includes[i] = std::move(scan.includes);
    if (header) {
      auto [it, added] = headerOk.try_emplace(files[i].filename().string(), ok[i]);
      if (!added) it->second = it->second && ok[i];
    }
  }
  // A header that includes one that may not share the unit may not either.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (!isHeaderFile(files[i]) || !headerOk[files[i].filename().string()]) continue;
      for (const std::string& inc : includes[i]) {
        auto it = headerOk.find(inc);
        if (it != headerOk.end() && !it->second) {
          headerOk[files[i].filename().string()] = false;
          changed = true;
          break;
        }
      }
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (isHeaderFile(files[i])) {
      ok[i] = false;
      continue;
    }
    for (const std::string& inc : includes[i]) {
      auto it = headerOk.find(inc);
      if (it != headerOk.end() && !it->second) ok[i] = false;
    }
  }
  return ok;
}

}  // namespace scc::tooling
