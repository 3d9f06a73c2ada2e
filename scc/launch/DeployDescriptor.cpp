#include "scc/launch/DeployDescriptor.h"

#include <libxml/xmlwriter.h>

#include <memory>

namespace scc::launch {

namespace {

const xmlChar* x(const char* s) {
  return reinterpret_cast<const xmlChar*>(s);
}
const xmlChar* x(const std::string& s) {
  return x(s.c_str());
}

struct BufferFree {
  void operator()(xmlBufferPtr b) const { xmlBufferFree(b); }
};
struct WriterFree {
  void operator()(xmlTextWriterPtr w) const { xmlFreeTextWriter(w); }
};

// The writer's calls return < 0 on failure; the first failure ends the document.
class Writer {
 public:
  explicit Writer(xmlTextWriterPtr w) : w_(w) {}
  [[nodiscard]] bool ok() const { return ok_; }
  void check(int rc) { ok_ = ok_ && rc >= 0; }
  void start(const char* name) { check(xmlTextWriterStartElement(w_, x(name))); }
  void end() { check(xmlTextWriterEndElement(w_)); }
  void attribute(const char* name, const std::string& value) {
    check(xmlTextWriterWriteAttribute(w_, x(name), x(value)));
  }
  void element(const char* name, const std::string& text) {
    check(xmlTextWriterWriteElement(w_, x(name), x(text)));
  }
  // "--" may not occur in an XML comment (a path could hold it).
  void comment(std::string text) {
    for (std::size_t i = text.find("--"); i != std::string::npos; i = text.find("--", i))
      text.replace(i, 2, "- -");
    check(xmlTextWriterWriteComment(w_, x(text)));
  }

 private:
  xmlTextWriterPtr w_;
  bool ok_ = true;
};

std::string offererName(const std::string& group) {
  return group + "RemoteStateOfferer";
}

void writeServer(Writer& w, const DeployPlan& plan, const DeployServer& s) {
  w.start("server");
  w.attribute("id", offererName(s.group));
  w.attribute("exe", plan.offerer);
  w.attribute("activation", "always");  // started with the node, restarted when it dies
  w.element("description",
            "The RemoteStateOfferer of statechart group " + s.group + " (scc-offerer(1))");
  w.element("option", "--group");
  w.element("option", s.group);
  for (const std::string& a : plan.arguments)
    w.element("option", a);
  // The node gives the offerer Offerer.Endpoints and Offerer.AdapterId from this.
  w.start("adapter");
  w.attribute("name", "Offerer");
  w.attribute("id", offererName(s.group));
  w.attribute("endpoints", "tcp -h " + s.address);
  w.end();
  w.end();
}

}  // namespace

std::string writeDeployDescriptor(const DeployPlan& plan, std::string& error) {
  std::unique_ptr<xmlBuffer, BufferFree> buffer(xmlBufferCreate());
  if (!buffer) {
    error = "libxml2 could not allocate a buffer";
    return {};
  }
  std::unique_ptr<xmlTextWriter, WriterFree> writer(xmlNewTextWriterMemory(buffer.get(), 0));
  if (!writer) {
    error = "libxml2 could not create a writer";
    return {};
  }
  Writer w(writer.get());
  w.check(xmlTextWriterSetIndent(writer.get(), 1));
  w.check(xmlTextWriterSetIndentString(writer.get(), x("  ")));
  w.check(xmlTextWriterStartDocument(writer.get(), nullptr, "UTF-8", nullptr));
  if (!plan.comment.empty()) w.comment(" " + plan.comment + " ");
  w.start("icegrid");
  w.start("application");
  w.attribute("name", plan.application);
  for (const DeployNode& n : plan.nodes) {
    w.start("node");
    w.attribute("name", n.name);
    w.element("description", "Offerers listening on " + n.address);
    for (const DeployServer& s : plan.servers) {
      if (s.node == n.name) writeServer(w, plan, s);
    }
    w.end();
  }
  w.end();
  w.end();
  w.check(xmlTextWriterEndDocument(writer.get()));
  writer.reset();  // flushes into the buffer
  if (!w.ok()) {
    error = "libxml2 failed to write the descriptor";
    return {};
  }
  return {reinterpret_cast<const char*>(xmlBufferContent(buffer.get())),
          static_cast<std::size_t>(xmlBufferLength(buffer.get()))};
}

}  // namespace scc::launch
