#pragma once
// Internal to scc/io: the libxml2 parse with safe options, element locations and attribute
// access. Nothing here is part of io's public interface.
#include <libxml/tree.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "scc/support/DiagnosticEngine.h"
#include "scc/support/SourceManager.h"

namespace scc::io::detail {

struct DocDeleter {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
using DocPtr = std::unique_ptr<xmlDoc, DocDeleter>;

// xmlInitParser and scc's global libxml2 settings, once per process (parseXml calls it).
void initLibxml();

// Parses a file already registered in `sources`. Network access, DTD loading and entity
// substitution are off; a DOCTYPE is refused before anything in it is used. Reports SCC0002 or
// SCC0003 and returns null on failure.
DocPtr parseXml(FileId file, const SourceManager& sources, DiagnosticEngine& diags);

// Computes element locations in document order: each element's '<' is searched forward from
// the previous one, and checked against the line libxml2 recorded.
class LocationCursor {
 public:
  LocationCursor(FileId file, const SourceManager& sources);
  SourceLoc locate(const xmlNode* element);

 private:
  // Line and column of `pos`, counted on from the last position (the cursor only moves forward;
  // the same result as SourceManager::locationOf, without its line table).
  SourceLoc at(std::size_t pos);

  FileId file_;
  const SourceManager& sources_;
  std::string_view text_;
  std::size_t offset_ = 0;
  std::size_t counted_ = 0;    // line breaks are counted up to here
  std::uint32_t line_ = 1;     // the line of counted_
  std::size_t lineStart_ = 0;  // the offset where that line starts
};

// Location of a node when no cursor is at hand (schema errors): searched backwards from the
// line libxml2 recorded.
SourceLoc locateNode(const xmlNode* node, FileId file, const SourceManager& sources);

[[nodiscard]] inline std::string_view name(const xmlNode* n) {
  return reinterpret_cast<const char*>(n->name);
}
[[nodiscard]] inline bool isElement(const xmlNode* n, std::string_view tag) {
  return n->type == XML_ELEMENT_NODE && name(n) == tag;
}
// Attribute value, or nullopt when absent.
std::optional<std::string> attribute(const xmlNode* element, const char* attr);
// Attribute value, or "" when absent.
std::string attributeOr(const xmlNode* element, const char* attr, std::string fallback = {});
// The element's text content (character data and CDATA of its children).
std::string textContent(const xmlNode* element);
// First child element, next sibling element.
const xmlNode* firstElement(const xmlNode* n);
const xmlNode* nextElement(const xmlNode* n);
// The number of element children of `n` (to reserve room for the model nodes they become).
std::size_t elementCount(const xmlNode* n);

}  // namespace scc::io::detail
