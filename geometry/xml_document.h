#pragma once
// One way to open an XML text for the import readers (SVG, AMF, 3MF): libxml2's streaming reader
// with no entity substitution, no network and every external entity refused (a SYSTEM entity
// naming a local file or a FIFO must neither be read nor block), its first error kept for a
// located Status, and the reader freed however the caller returns.
#include <libxml/xmlreader.h>

#include <memory>
#include <string>
#include <string_view>

namespace csgray::geometry {

struct XmlError {
    int line = 0;
    std::string message;  // the first error libxml2 reported, trailing newline trimmed
};

struct XmlReaderDeleter {
    void operator()(xmlTextReader* r) const { xmlFreeTextReader(r); }
};
using XmlReader = std::unique_ptr<xmlTextReader, XmlReaderDeleter>;

// Null when the text is too large for libxml2 or it cannot start. `err` (may be null) hears the
// reader's errors and must outlive it.
XmlReader open_xml_reader(std::string_view text, const std::string& display_name, XmlError* err);

// The line of the node the reader is on (the parser's own line runs ahead of it, up to the end of
// the buffer it has read), else the parser's.
int xml_node_line(xmlTextReader* reader);

}  // namespace csgray::geometry
