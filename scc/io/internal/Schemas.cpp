#include "scc/io/internal/Schemas.h"

#include <libxml/xmlschemas.h>

#include <array>
#include <mutex>
#include <string>
#include <string_view>

#include "scc/io/internal/Xml.h"

namespace scc::io::detail {

extern const std::string_view kSchema_group;
extern const std::string_view kSchema_state;
extern const std::string_view kSchema_profiles;

namespace {

std::string_view schemaText(SchemaKind kind) {
  switch (kind) {
    case SchemaKind::Group:
      return kSchema_group;
    case SchemaKind::State:
      return kSchema_state;
    case SchemaKind::Profiles:
      return kSchema_profiles;
  }
  return kSchema_state;
}

// Compiled once per process; a compiled xmlSchema is read-only during validation and can be
// shared by threads, each with its own validation context.
xmlSchemaPtr compiledSchema(SchemaKind kind) {
  static std::array<xmlSchemaPtr, 3> schemas{};
  static std::array<std::once_flag, 3> once;
  auto index = static_cast<std::size_t>(kind);
  std::call_once(once[index], [&] {
    std::string_view text = schemaText(kind);
    xmlSchemaParserCtxtPtr parser =
        xmlSchemaNewMemParserCtxt(text.data(), static_cast<int>(text.size()));
    schemas[index] = xmlSchemaParse(parser);
    xmlSchemaFreeParserCtxt(parser);
  });
  return schemas[index];
}

struct ValidationContext {
  FileId file;
  const SourceManager* sources;
  DiagnosticEngine* diags;
  int count = 0;
};

constexpr int kMaxSchemaErrorsPerFile = 20;

std::string schemaMessage(const char* raw) {
  std::string m = raw != nullptr ? raw : "schema violation";
  while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
    m.pop_back();
  // "Element 'Foo': ..." -> "<Foo>: ..." and "Element 'Foo', attribute 'bar': ..." ->
  // "<Foo> attribute 'bar': ...". The element's name ends at the first quote after it: the
  // first "': " would be the attribute's end in the second form.
  if (m.rfind("Element '", 0) == 0) {
    std::size_t end = m.find('\'', 9);
    if (end != std::string::npos && m.compare(end, 3, "': ") == 0) {
      m = "<" + m.substr(9, end - 9) + ">" + m.substr(end + 1);
    } else if (end != std::string::npos && m.compare(end, 14, "', attribute '") == 0) {
      m = "<" + m.substr(9, end - 9) + "> " + m.substr(end + 3);
    }
  }
  return m;
}

void onSchemaError(void* userData, xmlErrorPtr error) {
  auto* vc = static_cast<ValidationContext*>(userData);
  if (++vc->count > kMaxSchemaErrorsPerFile) return;
  SourceLoc loc;
  if (error->node != nullptr) {
    loc = locateNode(static_cast<const xmlNode*>(error->node), vc->file, *vc->sources);
  } else {
    loc.file = vc->file;
    loc.line = error->line > 0 ? static_cast<std::uint32_t>(error->line) : 0;
  }
  vc->diags->report(Rule::SchemaViolation, loc, schemaMessage(error->message));
}

}  // namespace

void compileSchemas() {
  for (SchemaKind kind : {SchemaKind::Group, SchemaKind::State, SchemaKind::Profiles})
    compiledSchema(kind);
}

bool validateSchema(xmlDoc* doc, SchemaKind kind, FileId file, const SourceManager& sources,
                    DiagnosticEngine& diags) {
  xmlSchemaPtr schema = compiledSchema(kind);
  if (schema == nullptr) {
    diags.report(Rule::SchemaViolation, SourceLoc{file, 0, 0, 0},
                 "internal error: scc's embedded schema does not compile");
    return false;
  }
  xmlSchemaValidCtxtPtr vctxt = xmlSchemaNewValidCtxt(schema);
  ValidationContext vc{file, &sources, &diags};
  xmlSchemaSetValidStructuredErrors(vctxt, onSchemaError, &vc);
  int rc = xmlSchemaValidateDoc(vctxt, doc);
  xmlSchemaFreeValidCtxt(vctxt);
  if (vc.count > kMaxSchemaErrorsPerFile) {
    diags.report(Rule::SchemaViolation, SourceLoc{file, 0, 0, 0},
                 std::to_string(vc.count - kMaxSchemaErrorsPerFile) +
                     " more schema violations in this file not shown");
  }
  return rc == 0;
}

}  // namespace scc::io::detail
