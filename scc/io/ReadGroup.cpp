// Builds a model::Group from a <StatechartGroup> document, and the profile tree from a
// <Profiles> document.
#include "scc/io/XmlReader.h"
#include "scc/io/internal/Read.h"
#include "scc/io/internal/Schemas.h"
#include "scc/io/internal/Xml.h"

namespace scc::io {
namespace {

using namespace detail;

void readProfileNode(const xmlNode* node, std::string_view parent, LocationCursor& cursor,
                     FileId file, DiagnosticEngine& diags, model::ProfileTree& tree) {
  SourceLoc loc = cursor.locate(node);
  std::string profileName = attributeOr(node, "name");
  const model::Profile* conflict = nullptr;
  tree.add(parent, profileName, loc, &conflict);
  if (conflict != nullptr) {
    auto& d =
        diags.report(Rule::ProfileConflict, loc,
                     "profile '" + profileName + "' is defined under '" + std::string(parent) +
                         "' here but under '" +
                         (conflict->parent ? conflict->parent->name : "Root") + "' elsewhere");
    if (conflict->loc.valid()) d.note(conflict->loc, "first defined here");
    (void)file;
  }
  for (const xmlNode* c = firstElement(node); c != nullptr; c = nextElement(c)) {
    if (isElement(c, "Package")) {
      cursor.locate(c);
      tree.addPackage(profileName, attributeOr(c, "name"));
    } else if (isElement(c, "Profile")) {
      readProfileNode(c, profileName, cursor, file, diags, tree);
    }
  }
}

}  // namespace

std::unique_ptr<model::Group> readGroup(FileId file, const SourceManager& sources,
                                        DiagnosticEngine& diags) {
  DocPtr doc = parseXml(file, sources, diags);
  if (!doc) return nullptr;
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!expectRoot(root, "StatechartGroup", file, sources, diags)) return nullptr;
  if (!validateSchema(doc.get(), SchemaKind::Group, file, sources, diags)) return nullptr;

  LocationCursor cursor(file, sources);
  auto group = std::make_unique<model::Group>();
  group->loc = cursor.locate(root);
  group->file = sources.path(file);
  group->dir = group->file.parent_path();
  group->name = attributeOr(root, "name");
  group->package = attributeOr(root, "package");
  group->generateContext = attribute(root, "generateContext");
  for (const xmlNode* c = firstElement(root); c != nullptr; c = nextElement(c)) {
    cursor.locate(c);
    std::string_view tag = name(c);
    if (tag == "Proxies") {
      for (const xmlNode* p = firstElement(c); p != nullptr; p = nextElement(p)) {
        group->proxies.push_back({attributeOr(p, "value"), cursor.locate(p)});
      }
    } else if (tag == "Configurations") {
      group->configurationsPresent = true;
      for (const xmlNode* p = firstElement(c); p != nullptr; p = nextElement(p)) {
        group->configurations.push_back(
            {attributeOr(p, "profileName"), textContent(p), cursor.locate(p)});
      }
    } else if (tag == "State") {
      model::StateEntry entry;
      entry.loc = cursor.locate(c);
      entry.filename = attributeOr(c, "filename");
      entry.visibilityText = attribute(c, "visibility");
      group->states.push_back(std::move(entry));
    }
  }
  return group;
}

bool readProfiles(FileId file, const SourceManager& sources, DiagnosticEngine& diags,
                  model::ProfileTree& tree) {
  DocPtr doc = parseXml(file, sources, diags);
  if (!doc) return false;
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!expectRoot(root, "Profiles", file, sources, diags)) return false;
  if (!validateSchema(doc.get(), SchemaKind::Profiles, file, sources, diags)) return false;
  LocationCursor cursor(file, sources);
  cursor.locate(root);
  for (const xmlNode* c = firstElement(root); c != nullptr; c = nextElement(c)) {
    readProfileNode(c, model::ProfileTree::kRoot, cursor, file, diags, tree);
  }
  return true;
}

}  // namespace scc::io
