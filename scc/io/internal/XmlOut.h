#pragma once
// Internal to scc/io: a small builder for the editor's XML style.
#include <string>
#include <string_view>

namespace scc::io::detail {

class XmlOut {
 public:
  XmlOut();
  // <tag
  XmlOut& open(std::string_view tag);
  // name="value" (or name='value' with quote '\'')
  XmlOut& attr(std::string_view name, std::string_view value, char quote = '"');
  // >\n and one level deeper
  XmlOut& endOpen();
  // />\n
  XmlOut& closeEmpty();
  // </tag>\n and one level up
  XmlOut& close(std::string_view tag);
  // <tag>text</tag>\n (text escaped)
  XmlOut& textElement(std::string_view tag, std::string_view text);
  // >text</tag>\n after open()+attr(): an element whose content is text
  XmlOut& textContent(std::string_view tag, std::string_view text);
  // An element that is <tag/> when empty; otherwise the caller writes children between
  // openList and closeList.
  XmlOut& emptyList(std::string_view tag) { return open(tag).closeEmpty(); }
  XmlOut& openList(std::string_view tag) { return open(tag).endOpen(); }
  std::string finish();

 private:
  void indent();
  std::string out_;
  int depth_ = 0;
};

std::string escapeAttribute(std::string_view value, char quote);
std::string escapeText(std::string_view text);

}  // namespace scc::io::detail
