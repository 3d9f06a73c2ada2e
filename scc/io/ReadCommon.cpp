// File loading and root-element checks shared by the readers.
#include <libxml/xmlreader.h>

#include "scc/io/XmlReader.h"
#include "scc/io/internal/Read.h"
#include "scc/io/internal/Schemas.h"
#include "scc/io/internal/Xml.h"
#include "scc/support/Files.h"

namespace scc::io {

void prepareReaders() {
  detail::initLibxml();
  detail::compileSchemas();
}

namespace {

// loadFile; with `missing`, a file that does not exist is flagged there instead of reported.
std::optional<FileId> load(const std::filesystem::path& path, SourceManager& sources,
                           DiagnosticEngine& diags, SourceLoc from, bool* missing) {
  if (missing != nullptr) *missing = false;
  std::string error;
  bool notFound = false;
  auto text = readFile(path, error, notFound);
  if (!text) {
    if (missing != nullptr && notFound) {
      *missing = true;
      return std::nullopt;
    }
    FileId id = sources.addPath(path.string());
    SourceLoc at = from.valid() ? from : SourceLoc{id, 0, 0, 0};
    diags.report(Rule::IoUnreadable, at, "cannot read '" + path.string() + "': " + error);
    return std::nullopt;
  }
  return sources.addFile(path.string(), std::move(*text));
}

}  // namespace

std::optional<FileId> loadFile(const std::filesystem::path& path, SourceManager& sources,
                               DiagnosticEngine& diags, SourceLoc from) {
  return load(path, sources, diags, from, nullptr);
}

std::optional<FileId> loadFile(const std::filesystem::path& path, SourceManager& sources,
                               DiagnosticEngine& diags, SourceLoc from, bool& missing) {
  return load(path, sources, diags, from, &missing);
}

std::optional<std::string> rootElementName(FileId file, const SourceManager& sources) {
  std::string_view text = sources.contents(file);
  if (text.empty() || text.size() > 0x7fffffff) return std::nullopt;
  xmlTextReaderPtr reader =
      xmlReaderForMemory(text.data(), static_cast<int>(text.size()), nullptr, nullptr,
                         XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (reader == nullptr) return std::nullopt;
  xmlTextReaderSetErrorHandler(
      reader, [](void*, const char*, xmlParserSeverities, xmlTextReaderLocatorPtr) {}, nullptr);
  std::optional<std::string> result;
  while (xmlTextReaderRead(reader) == 1) {
    if (xmlTextReaderNodeType(reader) == XML_READER_TYPE_ELEMENT) {
      result = reinterpret_cast<const char*>(xmlTextReaderConstLocalName(reader));
      break;
    }
    if (xmlTextReaderNodeType(reader) == XML_READER_TYPE_DOCUMENT_TYPE) break;
  }
  xmlFreeTextReader(reader);
  return result;
}

namespace detail {

bool expectRoot(const xmlNode* root, std::string_view expected, FileId file,
                const SourceManager& sources, DiagnosticEngine& diags) {
  if (root != nullptr && name(root) == expected && root->ns == nullptr) return true;
  SourceLoc loc = root != nullptr ? locateNode(root, file, sources) : SourceLoc{file, 1, 1, 0};
  std::string found = root != nullptr ? "<" + std::string(name(root)) + ">" : "no element";
  diags.report(Rule::XmlWrongRoot, loc,
               "expected a <" + std::string(expected) + "> root element, found " + found);
  return false;
}

}  // namespace detail
}  // namespace scc::io
