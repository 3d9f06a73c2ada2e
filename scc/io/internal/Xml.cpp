#include "scc/io/internal/Xml.h"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <climits>
#include <mutex>

#include "scc/support/Text.h"

namespace scc::io::detail {
namespace {

struct ParseContext {
  FileId file;
  const SourceManager* sources;
  DiagnosticEngine* diags;
  bool doctypeRefused = false;
  bool reported = false;
};

void initLibxml() {
  static std::once_flag once;
  std::call_once(once, [] {
    xmlInitParser();
    // Never let libxml2 fetch anything: no external entity loader at all.
    xmlSetExternalEntityLoader([](const char* url, const char*, xmlParserCtxtPtr) -> xmlParserInputPtr {
      (void)url;
      return nullptr;
    });
  });
}

void silentGenericError(void*, const char*, ...) {}

std::string cleanMessage(const char* message) {
  std::string m = message != nullptr ? message : "XML error";
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  return m;
}

void onParserError(void* userData, xmlErrorPtr error) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(userData);
  auto* pc = static_cast<ParseContext*>(ctxt->_private);
  if (pc == nullptr || pc->doctypeRefused || error->level < XML_ERR_ERROR || pc->reported) return;
  // libxml2 goes on after the first fatal error with follow-on noise; the first one is the
  // one that names the real problem.
  pc->reported = true;
  SourceLoc loc;
  loc.file = pc->file;
  loc.line = error->line > 0 ? static_cast<std::uint32_t>(error->line) : 1;
  loc.column = error->int2 > 0 ? static_cast<std::uint32_t>(error->int2) : 1;
  pc->diags->report(Rule::XmlMalformed, loc, "XML is not well-formed: " + cleanMessage(error->message));
}

void onInternalSubset(void* userData, const xmlChar* rootName, const xmlChar*, const xmlChar*) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(userData);
  auto* pc = static_cast<ParseContext*>(ctxt->_private);
  pc->doctypeRefused = true;
  SourceLoc loc = pc->sources->locationOf(pc->file, 0);
  std::string_view text = pc->sources->contents(pc->file);
  std::size_t at = text.find("<!DOCTYPE");
  if (at != std::string_view::npos) loc = pc->sources->locationOf(pc->file, at);
  pc->diags
      ->report(Rule::XmlDoctypeRefused, loc,
               "DOCTYPE declaration for <" + std::string(reinterpret_cast<const char*>(rootName)) +
                   "> refused: statechart files never need one, and scc does not expand entities")
      .note("remove the <!DOCTYPE ...> declaration and any entity references");
  xmlStopParser(ctxt);
}

}  // namespace

DocPtr parseXml(FileId file, const SourceManager& sources, DiagnosticEngine& diags) {
  initLibxml();
  std::string_view text = sources.contents(file);
  if (text.size() > static_cast<std::size_t>(INT_MAX / 2)) {
    diags.report(Rule::IoUnreadable, SourceLoc{file, 0, 0, 0}, "file is too large to be a statechart file (over 1 GiB)");
    return nullptr;
  }
  xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
  if (ctxt == nullptr) {
    diags.report(Rule::IoUnreadable, SourceLoc{file, 0, 0, 0}, "out of memory creating the XML parser");
    return nullptr;
  }
  ParseContext pc{file, &sources, &diags};
  ctxt->_private = &pc;
  ctxt->sax->internalSubset = onInternalSubset;
  ctxt->sax->serror = onParserError;
  ctxt->vctxt.error = silentGenericError;
  ctxt->vctxt.warning = silentGenericError;
  xmlSetGenericErrorFunc(nullptr, silentGenericError);
  const std::string& path = sources.path(file);
  // No XML_PARSE_NOENT (entity substitution), no DTDLOAD/DTDATTR/DTDVALID, no XINCLUDE.
  const int options = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOCDATA;
  xmlDoc* doc = xmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), path.c_str(), nullptr, options);
  bool wellFormed = ctxt->wellFormed != 0;
  xmlFreeParserCtxt(ctxt);
  DocPtr result(doc);
  if (pc.doctypeRefused) return nullptr;
  if (!result || !wellFormed) {
    if (!pc.reported) diags.report(Rule::XmlMalformed, SourceLoc{file, 1, 1, 0}, "XML is not well-formed");
    return nullptr;
  }
  if (xmlDocGetRootElement(result.get()) == nullptr) {
    diags.report(Rule::XmlMalformed, SourceLoc{file, 1, 1, 0}, "XML document has no root element");
    return nullptr;
  }
  return result;
}

LocationCursor::LocationCursor(FileId file, const SourceManager& sources)
    : file_(file), sources_(sources), text_(sources.contents(file)) {}

SourceLoc LocationCursor::locate(const xmlNode* element) {
  std::string_view tag = name(element);
  auto recordedLine = static_cast<std::uint32_t>(xmlGetLineNo(element));
  std::size_t pos = offset_;
  while ((pos = text_.find('<', pos)) != std::string_view::npos) {
    if (text_.compare(pos + 1, tag.size(), tag) == 0) {
      char next = pos + 1 + tag.size() < text_.size() ? text_[pos + 1 + tag.size()] : '>';
      if (next == ' ' || next == '\t' || next == '\n' || next == '\r' || next == '/' || next == '>') break;
    }
    ++pos;
  }
  if (pos == std::string_view::npos) return locateNode(element, file_, sources_);
  SourceLoc loc = sources_.locationOf(file_, pos);
  if (recordedLine != 0 && loc.line > recordedLine) return locateNode(element, file_, sources_);
  offset_ = pos + 1;
  return loc;
}

SourceLoc locateNode(const xmlNode* node, FileId file, const SourceManager& sources) {
  SourceLoc loc;
  loc.file = file;
  auto line = static_cast<std::uint32_t>(node != nullptr ? xmlGetLineNo(node) : 0);
  if (line == 0 || line > 0x7fffffff) return loc;
  loc.line = line;
  loc.column = 1;
  if (node->type != XML_ELEMENT_NODE) return loc;
  std::string needle = "<" + std::string(name(node));
  for (std::uint32_t l = line; l >= 1 && l + 8 > line; --l) {
    std::string_view text = sources.lineText(file, l);
    std::size_t at = text.rfind(needle);
    if (at != std::string_view::npos) {
      std::string_view all = sources.contents(file);
      std::size_t lineStart = static_cast<std::size_t>(text.data() - all.data());
      return sources.locationOf(file, lineStart + at);
    }
  }
  return loc;
}

std::optional<std::string> attribute(const xmlNode* element, const char* attr) {
  for (const xmlAttr* a = element->properties; a != nullptr; a = a->next) {
    if (std::string_view(reinterpret_cast<const char*>(a->name)) != attr || a->ns != nullptr) continue;
    const xmlNode* c = a->children;
    if (c == nullptr) return std::string();
    if (c->next == nullptr && c->type == XML_TEXT_NODE) return std::string(reinterpret_cast<const char*>(c->content));
    xmlChar* v = xmlNodeListGetString(element->doc, c, 1);
    std::string s = v != nullptr ? reinterpret_cast<const char*>(v) : "";
    xmlFree(v);
    return s;
  }
  return std::nullopt;
}

std::string attributeOr(const xmlNode* element, const char* attr, std::string fallback) {
  auto v = attribute(element, attr);
  return v ? std::move(*v) : std::move(fallback);
}

std::string textContent(const xmlNode* element) {
  std::string out;
  for (const xmlNode* c = element->children; c != nullptr; c = c->next) {
    if ((c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) && c->content != nullptr) {
      out += reinterpret_cast<const char*>(c->content);
    }
  }
  return out;
}

const xmlNode* firstElement(const xmlNode* n) {
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) return c;
  }
  return nullptr;
}

const xmlNode* nextElement(const xmlNode* n) {
  for (const xmlNode* c = n->next; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) return c;
  }
  return nullptr;
}

}  // namespace scc::io::detail
