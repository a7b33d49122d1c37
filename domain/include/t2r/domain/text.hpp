// Text helpers with one home: the escaping rule for the HTML and SVG the project writes (episode pages, charts,
// scenes), and what counts as well-formed UTF-8 (diagnostic excerpts, LLM reply names).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace t2r::domain {

// `s` as XML/HTML character data or an attribute value: & < > " ' become references, and control characters XML 1.0
// does not allow (all below 0x20 but tab, newline and carriage return) are dropped. Other bytes are kept as they are.
std::string xml_escape(std::string_view s);

// The length (2 to 4) of the well-formed UTF-8 sequence that starts at s[i], or 0 when none does: an ASCII byte, a
// continuation byte, a lead byte 0xC0, 0xC1 or 0xF5-0xFF, a truncated sequence, an overlong form, a surrogate, or a
// code point beyond U+10FFFF.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i);

}  // namespace t2r::domain
