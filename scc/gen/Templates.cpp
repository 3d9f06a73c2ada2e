#include "scc/gen/Templates.h"

#include "scc/io/XmlReader.h"
#include "scc/support/Paths.h"

namespace scc::gen {
namespace fs = std::filesystem;

struct TemplateSet::Impl {
  std::map<std::string, std::unique_ptr<kainjow::mustache::mustache>> templates;
};

TemplateSet::TemplateSet() : impl_(std::make_unique<Impl>()) {}
TemplateSet::~TemplateSet() = default;

std::unique_ptr<TemplateSet> TemplateSet::load(const fs::path& dir, SourceManager& sources,
                                               DiagnosticEngine& diags) {
  auto set = std::unique_ptr<TemplateSet>(new TemplateSet());
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    diags.report(Rule::IoUnreadable, SourceLoc{sources.addPath(dir.string()), 0, 0, 0},
                 "template folder not found; pass --templates DIR");
    return nullptr;
  }
  bool ok = true;
  for (const auto& item : fs::directory_iterator(dir, ec)) {
    if (item.path().extension() != ".mustache") continue;
    auto file = io::loadFile(item.path(), sources, diags);
    if (!file) {
      ok = false;
      continue;
    }
    auto t = std::make_unique<kainjow::mustache::mustache>(std::string(sources.contents(*file)));
    if (!t->is_valid()) {
      diags.report(Rule::IoUnreadable, SourceLoc{*file, 0, 0, 0},
                   "template does not parse: " + t->error_message());
      ok = false;
      continue;
    }
    set->impl_->templates.emplace(item.path().stem().string(), std::move(t));
  }
  for (const char* required : {"state.generated.h", "context.generated.h", "plugin.generated.cpp",
                               "skeleton.h", "skeleton.cpp", "clang-format"}) {
    if (!set->has(required)) {
      diags.report(
          Rule::IoUnreadable,
          SourceLoc{sources.addPath((dir / (std::string(required) + ".mustache")).string()), 0, 0,
                    0},
          "template missing: scc generate needs it");
      ok = false;
    }
  }
  return ok ? std::move(set) : nullptr;
}

bool TemplateSet::has(const std::string& name) const {
  return impl_->templates.contains(name);
}

std::string TemplateSet::render(const std::string& name,
                                const kainjow::mustache::data& data) const {
  auto it = impl_->templates.find(name);
  if (it == impl_->templates.end()) return {};
  return it->second->render(data);
}

fs::path defaultTemplatesDir() {
  std::error_code ec;
  fs::path installed = executableDir() / ".." / "share" / "scc" / "templates";
  if (fs::is_directory(installed, ec)) return fs::weakly_canonical(installed, ec);
  return fs::path(SCC_SOURCE_TEMPLATES_DIR);
}

}  // namespace scc::gen
