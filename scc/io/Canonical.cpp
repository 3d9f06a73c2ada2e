#include "scc/io/Canonical.h"

#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"
#include "scc/io/internal/Xml.h"

namespace scc::io {
namespace {

// The first comment or processing instruction in the document, if any.
const xmlNode* findDroppedContent(const xmlNode* n) {
  for (; n != nullptr; n = n->next) {
    if (n->type == XML_COMMENT_NODE || n->type == XML_PI_NODE) return n;
    if (n->type == XML_ELEMENT_NODE) {
      if (const xmlNode* inner = findDroppedContent(n->children)) return inner;
    }
  }
  return nullptr;
}

// Where the comment or processing instruction starts. libxml2 records only a line for it (and
// for a comment that spans lines not necessarily the first): the start is the last "<!--" or
// "<?" on that line or before it.
SourceLoc droppedContentLoc(const xmlNode* dropped, FileId file, const SourceManager& sources) {
  std::string_view opener = dropped->type == XML_COMMENT_NODE ? "<!--" : "<?";
  auto line = static_cast<std::uint32_t>(xmlGetLineNo(dropped));
  for (std::uint32_t l = line; l >= 1 && l + 1000 > line; --l) {
    std::string_view text = sources.lineText(file, l);
    std::size_t at = text.rfind(opener);
    if (at == std::string_view::npos) continue;
    std::string_view all = sources.contents(file);
    return sources.locationOf(file, static_cast<std::size_t>(text.data() - all.data()) + at);
  }
  return SourceLoc{file, line, line != 0 ? 1U : 0U, 0};
}

}  // namespace

std::optional<std::string> canonicalText(FileId file, const SourceManager& sources,
                                         DiagnosticEngine& diags) {
  auto root = rootElementName(file, sources);
  {
    detail::DocPtr doc = detail::parseXml(file, sources, diags);
    if (!doc) return std::nullopt;
    if (const xmlNode* dropped = findDroppedContent(doc->children)) {
      SourceLoc loc = droppedContentLoc(dropped, file, sources);
      diags
          .report(Rule::NotCanonical, loc,
                  std::string(dropped->type == XML_COMMENT_NODE ? "an XML comment"
                                                                : "a processing instruction") +
                      " would be lost by rewriting this file; scc format leaves the file unchanged")
          .note("move the text into a <Description> element, or remove it");
      return std::nullopt;
    }
  }
  if (root == "State") {
    auto state = readState(file, sources, diags);
    return state ? std::optional(writeState(*state)) : std::nullopt;
  }
  if (root == "StatechartGroup") {
    auto group = readGroup(file, sources, diags);
    return group ? std::optional(writeGroup(*group)) : std::nullopt;
  }
  if (root == "Profiles") {
    model::ProfileTree tree;
    return readProfiles(file, sources, diags, tree) ? std::optional(writeProfiles(tree))
                                                    : std::nullopt;
  }
  diags.report(
      Rule::XmlWrongRoot, SourceLoc{file, 1, 1, 0},
      "not a statechart file: expected a <State>, <StatechartGroup> or <Profiles> root element" +
          (root ? ", found <" + *root + ">" : std::string()));
  return std::nullopt;
}

}  // namespace scc::io
