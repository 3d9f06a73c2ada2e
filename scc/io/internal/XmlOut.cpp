#include "scc/io/internal/XmlOut.h"

namespace scc::io::detail {

std::string escapeAttribute(std::string_view value, char quote) {
  std::string out;
  out.reserve(value.size());
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += quote == '"' ? "&quot;" : "\"";
        break;
      case '\'':
        out += quote == '\'' ? "&apos;" : "'";
        break;
      // A literal line break in an attribute would be read back as a space.
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string escapeText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

XmlOut::XmlOut() {
  out_ = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
}

void XmlOut::indent() {
  out_.append(static_cast<std::size_t>(depth_), '\t');
}

XmlOut& XmlOut::open(std::string_view tag) {
  indent();
  out_ += '<';
  out_ += tag;
  return *this;
}

XmlOut& XmlOut::attr(std::string_view name, std::string_view value, char quote) {
  out_ += ' ';
  out_ += name;
  out_ += '=';
  out_ += quote;
  out_ += escapeAttribute(value, quote);
  out_ += quote;
  return *this;
}

XmlOut& XmlOut::endOpen() {
  out_ += ">\n";
  ++depth_;
  return *this;
}

XmlOut& XmlOut::closeEmpty() {
  out_ += "/>\n";
  return *this;
}

XmlOut& XmlOut::close(std::string_view tag) {
  --depth_;
  indent();
  out_ += "</";
  out_ += tag;
  out_ += ">\n";
  return *this;
}

XmlOut& XmlOut::textElement(std::string_view tag, std::string_view text) {
  open(tag);
  return textContent(tag, text);
}

XmlOut& XmlOut::textContent(std::string_view tag, std::string_view text) {
  out_ += '>';
  out_ += escapeText(text);
  out_ += "</";
  out_ += tag;
  out_ += ">\n";
  return *this;
}

std::string XmlOut::finish() {
  out_ += '\n';  // the editor ends every file with an empty line
  return std::move(out_);
}

}  // namespace scc::io::detail
