// Text placed in XML or HTML documents (SVG plots, the report page).
#ifndef DEFORMPLAN_CORE_BASE_XML_TEXT_H_
#define DEFORMPLAN_CORE_BASE_XML_TEXT_H_

#include <string>

namespace deformplan {

// `text` with &, <, > and " replaced by their entities, safe in element text and in
// double-quoted attribute values.
std::string EscapeXml(const std::string& text);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_XML_TEXT_H_
