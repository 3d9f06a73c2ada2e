#include "scc/io/internal/Xml.h"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <climits>
#include <cstring>
#include <memory>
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

}  // namespace

void initLibxml() {
  static std::once_flag once;
  std::call_once(once, [] {
    xmlInitParser();
    // Never let libxml2 fetch anything: no external entity loader at all.
    xmlSetExternalEntityLoader(
        [](const char* url, const char*, xmlParserCtxtPtr) -> xmlParserInputPtr {
          (void)url;
          return nullptr;
        });
  });
}

namespace {

void silentGenericError(void*, const char*, ...) {}

// One parser context per thread, used for every file: xmlCtxtReadMemory resets it before each
// parse (well-formedness, stop state, errors, options), and its dictionary of element and
// attribute names is shared by the documents it builds instead of being rebuilt for each file.
struct ParserCtxtDeleter {
  void operator()(xmlParserCtxt* ctxt) const { xmlFreeParserCtxt(ctxt); }
};

xmlParserCtxtPtr threadParserContext() {
  thread_local std::unique_ptr<xmlParserCtxt, ParserCtxtDeleter> ctxt;
  if (!ctxt) ctxt.reset(xmlNewParserCtxt());
  return ctxt.get();
}

std::string cleanMessage(const char* message) {
  std::string m = message != nullptr ? message : "XML error";
  while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
    m.pop_back();
  return m;
}

// True if `loc` is at (or past) the end of the file: the error is that the file stops early.
bool atEndOfFile(SourceLoc loc, const SourceManager& sources) {
  SourceLoc end = sources.locationOf(loc.file, sources.contents(loc.file).size());
  return loc.line > end.line || (loc.line == end.line && loc.column >= end.column);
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
  auto& d = pc->diags->report(Rule::XmlMalformed, loc,
                              "XML is not well-formed: " + cleanMessage(error->message));
  if (atEndOfFile(loc, *pc->sources)) d.note("the file ends here; it may have been cut short");
}

// "UTF-16" or "UTF-32" if the text is in one of them (a byte order mark, or the "<" of the
// first tag as a wide character). libxml2 would read it, but scc's locations, carets and
// rewrites all work on the bytes as UTF-8, and scc-format(5) says the files are UTF-8.
std::string_view wideEncoding(std::string_view text) {
  auto begins = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  using namespace std::string_view_literals;
  if (begins("\x00\x00\xFE\xFF"sv) || begins("\xFF\xFE\x00\x00"sv) || begins("\x00\x00\x00<"sv) ||
      begins("<\x00\x00\x00"sv)) {
    return "UTF-32";
  }
  if (begins("\xFE\xFF"sv) || begins("\xFF\xFE"sv) || begins("\x00<"sv) || begins("<\x00"sv)) {
    return "UTF-16";
  }
  return {};
}

// Reports what makes the text unreadable before libxml2 sees it: nothing in it, or a wide
// encoding. False if it did.
bool checkText(FileId file, std::string_view text, const SourceManager& sources,
               DiagnosticEngine& diags) {
  if (trim(text).empty()) {
    diags.report(Rule::XmlMalformed, SourceLoc{file, 0, 0, 0},
                 text.empty() ? "the file is empty" : "the file holds nothing but white space");
    return false;
  }
  if (std::string_view wide = wideEncoding(text); !wide.empty()) {
    diags
        .report(Rule::XmlNotUtf8, SourceLoc{file, 0, 0, 0},
                "the file is " + std::string(wide) + " encoded; statechart files are UTF-8")
        .note("convert it, e.g. iconv -f " + std::string(wide) +
              " -t UTF-8, and set encoding=\"utf-8\" in its "
              "XML declaration");
    return false;
  }
  // libxml2 stops at a NUL byte as at the end of the text: whatever follows one would be
  // neither parsed nor reported, and `scc format` would drop it. (A file that does not even
  // start like XML gets the parser's own error.)
  std::string_view start = trim(text);
  if (start.starts_with("\xEF\xBB\xBF")) start.remove_prefix(3);
  std::size_t nul = text.find('\0');
  if (nul != std::string_view::npos && start.starts_with('<')) {
    SourceLoc loc = sources.locationOf(file, nul);
    diags.report(Rule::XmlMalformed, loc, "the file holds a NUL byte; statechart files are text")
        .note(
            "XML parsers stop at a NUL: the " + std::to_string(text.size() - nul - 1) +
            " bytes after it would be ignored; remove it (and whatever a tool appended after it)");
    return false;
  }
  return true;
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
    diags.report(Rule::IoUnreadable, SourceLoc{file, 0, 0, 0},
                 "file is too large to be a statechart file (over 1 GiB)");
    return nullptr;
  }
  if (!checkText(file, text, sources, diags)) return nullptr;
  xmlParserCtxtPtr ctxt = threadParserContext();
  if (ctxt == nullptr) {
    diags.report(Rule::IoUnreadable, SourceLoc{file, 0, 0, 0},
                 "out of memory creating the XML parser");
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
  // XML_PARSE_COMPACT keeps short text (most attribute values) inside its node instead of in an
  // allocation of its own; it only asks that the tree is not modified, and scc only reads it.
  const int options = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOCDATA | XML_PARSE_COMPACT;
  xmlDoc* doc = xmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), path.c_str(),
                                  nullptr, options);
  bool wellFormed = ctxt->wellFormed != 0;
  ctxt->_private = nullptr;
  DocPtr result(doc);
  if (pc.doctypeRefused) return nullptr;
  if (!result || !wellFormed) {
    if (!pc.reported)
      diags.report(Rule::XmlMalformed, SourceLoc{file, 1, 1, 0}, "XML is not well-formed");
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

namespace {

// If a comment, CDATA section or processing instruction starts at `pos`, the offset just past
// its end (the end of the text if it is not closed); else `pos`.
std::size_t endOfNonElement(std::string_view text, std::size_t pos) {
  if (pos + 1 >= text.size() || (text[pos + 1] != '!' && text[pos + 1] != '?'))
    return pos;  // the usual case
  struct Span {
    std::string_view open, close;
  };
  for (Span span : {Span{"<!--", "-->"}, Span{"<![CDATA[", "]]>"}, Span{"<?", "?>"}}) {
    if (text.compare(pos, span.open.size(), span.open) != 0) continue;
    std::size_t close = text.find(span.close, pos + span.open.size());
    return close == std::string_view::npos ? text.size() : close + span.close.size();
  }
  return pos;
}

}  // namespace

SourceLoc LocationCursor::locate(const xmlNode* element) {
  std::string_view tag = name(element);
  auto recordedLine = static_cast<std::uint32_t>(xmlGetLineNo(element));
  std::size_t pos = offset_;
  while ((pos = text_.find('<', pos)) != std::string_view::npos) {
    // A tag inside a comment (an old version kept in the file), CDATA or a processing
    // instruction is no element: skip to its end.
    if (std::size_t end = endOfNonElement(text_, pos); end != pos) {
      pos = end;
      continue;
    }
    if (text_.compare(pos + 1, tag.size(), tag) == 0) {
      char next = pos + 1 + tag.size() < text_.size() ? text_[pos + 1 + tag.size()] : '>';
      if (next == ' ' || next == '\t' || next == '\n' || next == '\r' || next == '/' || next == '>')
        break;
    }
    ++pos;
  }
  if (pos == std::string_view::npos) return locateNode(element, file_, sources_);
  SourceLoc loc = at(pos);
  if (recordedLine != 0 && loc.line > recordedLine) return locateNode(element, file_, sources_);
  offset_ = pos + 1;
  return loc;
}

SourceLoc LocationCursor::at(std::size_t pos) {
  if (pos < counted_) return sources_.locationOf(file_, pos);
  const char* begin = text_.data();
  for (std::size_t p = counted_; p < pos;) {
    const void* nl = std::memchr(begin + p, '\n', pos - p);
    if (nl == nullptr) break;
    p = static_cast<std::size_t>(static_cast<const char*>(nl) - begin) + 1;
    ++line_;
    lineStart_ = p;
  }
  counted_ = pos;
  SourceLoc loc;
  loc.file = file_;
  loc.line = line_;
  loc.column = static_cast<std::uint32_t>(pos - lineStart_) + 1;
  loc.offset = static_cast<std::uint32_t>(pos);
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
    if (std::string_view(reinterpret_cast<const char*>(a->name)) != attr || a->ns != nullptr)
      continue;
    const xmlNode* c = a->children;
    if (c == nullptr) return std::string();
    if (c->next == nullptr && c->type == XML_TEXT_NODE)
      return std::string(reinterpret_cast<const char*>(c->content));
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

std::size_t elementCount(const xmlNode* n) {
  std::size_t count = 0;
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) ++count;
  }
  return count;
}

}  // namespace scc::io::detail
