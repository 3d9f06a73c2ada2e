#include "scc/sim/UrdfLines.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include <memory>

namespace scc::sim {

namespace {

// Keeps the first error: libxml2 goes on after it with follow-on noise.
void firstError(void* data, xmlErrorPtr error) {
  auto* out = static_cast<std::optional<std::pair<int, std::string>>*>(data);
  if (out->has_value() || error == nullptr || error->level < XML_ERR_ERROR) return;
  std::string message = error->message != nullptr ? error->message : "not well-formed XML";
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  *out = std::make_pair(error->line, message);
}

void collect(xmlNode* node, std::map<std::pair<std::string, std::string>, int>& out) {
  for (xmlNode* n = node; n != nullptr; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    const std::string tag = reinterpret_cast<const char*>(n->name);
    if (tag == "link" || tag == "joint") {
      if (xmlChar* name = xmlGetProp(n, reinterpret_cast<const xmlChar*>("name"))) {
        out.emplace(std::make_pair(tag, std::string(reinterpret_cast<const char*>(name))),
                    int(xmlGetLineNo(n)));
        xmlFree(name);
      }
    }
    collect(n->children, out);
  }
}

}  // namespace

UrdfLines::UrdfLines(const std::string& xml) {
  std::unique_ptr<xmlParserCtxt, decltype(&xmlFreeParserCtxt)> ctxt(xmlNewParserCtxt(),
                                                                    xmlFreeParserCtxt);
  if (!ctxt) return;
  // libxml2's error handler is per thread: set for this parse only.
  xmlSetStructuredErrorFunc(&syntaxError_, firstError);
  // No network, no entity expansion: a robot file is data.
  xmlDocPtr doc = xmlCtxtReadMemory(ctxt.get(), xml.data(), int(xml.size()), "urdf", nullptr,
                                    XML_PARSE_NONET | XML_PARSE_BIG_LINES);
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  if (doc != nullptr) {
    collect(xmlDocGetRootElement(doc), lines_);
    xmlFreeDoc(doc);
  }
}

std::optional<int> UrdfLines::line(const std::string& element, const std::string& name) const {
  const auto it = lines_.find({element, name});
  if (it == lines_.end()) return std::nullopt;
  return it->second;
}

}  // namespace scc::sim
