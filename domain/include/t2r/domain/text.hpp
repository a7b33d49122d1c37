// Text for markup: the one escaping rule for the HTML and SVG the project writes (episode pages, charts, scenes).
#pragma once

#include <string>
#include <string_view>

namespace t2r::domain {

// `s` as XML/HTML character data or an attribute value: & < > " ' become references, and control characters XML 1.0
// does not allow (all below 0x20 but tab, newline and carriage return) are dropped. Other bytes are kept as they are.
std::string xml_escape(std::string_view s);

}  // namespace t2r::domain
