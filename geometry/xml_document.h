#pragma once
// One way to open an XML text for the import readers (SVG, AMF, 3MF): libxml2's streaming reader
// with no entity substitution, no network and every external entity refused (a SYSTEM entity
// naming a local file or a FIFO must neither be read nor block), its first error kept for a
// located Status, and the reader freed however the caller returns.
#include <libxml/xmlreader.h>

#include <memory>
#include <string>
#include <string_view>

#include "core/status.h"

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

// How a read loop ended, as the reader's Status: `result` (the loop's own error) if it failed,
// else "malformed WHAT: <libxml2's first error>" at its line when the last xmlTextReaderRead
// returned an error (`ret` != 0) or libxml2 reported one, else success.
Status xml_read_end(Status result, int ret, const XmlError& err, const std::string& display_name, const std::string& what);

}  // namespace csgray::geometry
