#include "scc/io/XmlTextWriter.h"

#include <libxml/xmlwriter.h>

namespace scc::io {

namespace {

const xmlChar* x(const char* s) {
  return reinterpret_cast<const xmlChar*>(s);
}

// One UTF-8 sequence at `i`: its code point and length, or length 0 when it is not valid.
std::pair<char32_t, std::size_t> decode(std::string_view s, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char b = byte(i);
  if (b < 0x80) return {b, 1};
  std::size_t n = 0;
  if (b >= 0xC2 && b < 0xE0) n = 2;
  if (b >= 0xE0 && b < 0xF0) n = 3;
  if (b >= 0xF0 && b < 0xF5) n = 4;
  if (n == 0 || i + n > s.size()) return {0, 0};
  char32_t c = b & (n == 2 ? 0x1F : n == 3 ? 0x0F : 0x07);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {0, 0};
    c = (c << 6) | (byte(i + k) & 0x3F);
  }
  // Overlong forms, surrogates and what lies beyond Unicode are not UTF-8.
  if ((n == 3 && c < 0x800) || (n == 4 && (c < 0x10000 || c > 0x10FFFF)) ||
      (c >= 0xD800 && c <= 0xDFFF)) {
    return {0, 0};
  }
  return {c, n};
}

bool xmlChar10(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
         (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

}  // namespace

std::string xmlSafeText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    auto [c, n] = decode(text, i);
    if (n == 0 || !xmlChar10(c)) {
      out += "\xEF\xBF\xBD";
      i += n == 0 ? 1 : n;
      continue;
    }
    out.append(text.substr(i, n));
    i += n;
  }
  return out;
}

struct XmlTextWriter::Buffers {
  xmlBufferPtr buffer = nullptr;
  xmlTextWriterPtr writer = nullptr;
  ~Buffers() {
    if (writer != nullptr) xmlFreeTextWriter(writer);
    if (buffer != nullptr) xmlBufferFree(buffer);
  }
};

XmlTextWriter::XmlTextWriter() : b_(std::make_unique<Buffers>()) {
  b_->buffer = xmlBufferCreate();
  b_->writer = b_->buffer != nullptr ? xmlNewTextWriterMemory(b_->buffer, 0) : nullptr;
  if (b_->writer == nullptr) {
    ok_ = false;
    return;
  }
  check(xmlTextWriterSetIndent(b_->writer, 1));
  check(xmlTextWriterSetIndentString(b_->writer, x("  ")));
  check(xmlTextWriterStartDocument(b_->writer, nullptr, "UTF-8", nullptr));
}

XmlTextWriter::~XmlTextWriter() = default;

void XmlTextWriter::start(const char* name) {
  if (ok_) check(xmlTextWriterStartElement(b_->writer, x(name)));
}

void XmlTextWriter::end() {
  if (ok_) check(xmlTextWriterEndElement(b_->writer));
}

void XmlTextWriter::attribute(const char* name, std::string_view value) {
  if (ok_) check(xmlTextWriterWriteAttribute(b_->writer, x(name), x(xmlSafeText(value).c_str())));
}

void XmlTextWriter::element(const char* name, std::string_view text) {
  if (ok_) check(xmlTextWriterWriteElement(b_->writer, x(name), x(xmlSafeText(text).c_str())));
}

void XmlTextWriter::cdataElement(const char* name, std::string_view text) {
  start(name);
  cdata(text);
  end();
}

void XmlTextWriter::cdata(std::string_view text) {
  // A "]]>" in it would end the section: it is split there, "]]" ending one section and ">"
  // starting the next.
  std::string safe = xmlSafeText(text);
  std::size_t from = 0;
  while (ok_) {
    std::size_t at = safe.find("]]>", from);
    std::string part = safe.substr(from, at == std::string::npos ? at : at + 2 - from);
    check(xmlTextWriterWriteCDATA(b_->writer, x(part.c_str())));
    if (at == std::string::npos) break;
    from = at + 2;
  }
}

void XmlTextWriter::comment(std::string_view text) {
  std::string safe = xmlSafeText(text);
  for (std::size_t i = safe.find("--"); i != std::string::npos; i = safe.find("--", i))
    safe.replace(i, 2, "- -");
  if (ok_) check(xmlTextWriterWriteComment(b_->writer, x(safe.c_str())));
}

std::optional<std::string> XmlTextWriter::finish() {
  if (ok_) check(xmlTextWriterEndDocument(b_->writer));
  if (b_->writer != nullptr) {
    xmlFreeTextWriter(b_->writer);  // flushes into the buffer
    b_->writer = nullptr;
  }
  if (!ok_) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(xmlBufferContent(b_->buffer)),
                     static_cast<std::size_t>(xmlBufferLength(b_->buffer)));
}

}  // namespace scc::io
