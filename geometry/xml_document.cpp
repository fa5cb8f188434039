#include "geometry/xml_document.h"

#include <libxml/parserInternals.h>

#include <limits>
#include <mutex>

namespace csgray::geometry {

namespace {

// libxml2's generic (unstructured) error callback, silenced: its encoding errors bypass the
// reader's handler and would print to stderr (the structured handler still reports them).
void ignore_generic_error(void*, const char*, ...) {}

void on_xml_error(void* ctx, xmlErrorPtr e) {
    auto* err = static_cast<XmlError*>(ctx);
    if (!err || !err->message.empty() || !e) return;
    err->line = e->line;
    err->message = e->message ? e->message : "malformed XML";
    while (!err->message.empty() && (err->message.back() == '\n' || err->message.back() == ' ')) err->message.pop_back();
}

// No import reads anything beyond its own text: without XML_PARSE_NOENT libxml2 2.9.14 leaves
// external entities unexpanded already; refusing them here also covers a DTD or an entity it
// would load for any other reason.
xmlParserInputPtr refuse_external_entity(const char*, const char*, xmlParserCtxtPtr) { return nullptr; }

}  // namespace

XmlReader open_xml_reader(std::string_view text, const std::string& display_name, XmlError* err) {
    static std::once_flag init;
    std::call_once(init, [] {
        xmlInitParser();
        xmlSetExternalEntityLoader(refuse_external_entity);
    });
    xmlSetGenericErrorFunc(nullptr, ignore_generic_error);
    if (text.size() > size_t(std::numeric_limits<int>::max())) return nullptr;
    XmlReader r(xmlReaderForMemory(text.data(), int(text.size()), display_name.c_str(), nullptr, XML_PARSE_NONET));
    if (r && err) xmlTextReaderSetStructuredErrorHandler(r.get(), on_xml_error, err);
    return r;
}

int xml_node_line(xmlTextReader* reader) {
    const xmlNodePtr node = xmlTextReaderCurrentNode(reader);
    const long line = node ? xmlGetLineNo(node) : -1;
    return line > 0 && line < 2147483647L ? int(line) : xmlTextReaderGetParserLineNumber(reader);
}

Status xml_read_end(Status result, int ret, const XmlError& err, const std::string& display_name, const std::string& what) {
    if (!result.ok) return result;
    if (ret != 0 || !err.message.empty())
        return Status::error({display_name, err.line, 0, {}},
                             "malformed " + what + ": " + (err.message.empty() ? std::string("XML error") : err.message));
    return Status::success();
}

}  // namespace csgray::geometry
