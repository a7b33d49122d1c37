// Private to the PDDL reader: the S-expression tree of a PDDL file, with byte ranges, and its `; t2r:` comments.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"

namespace t2r::translators::pddl {

struct SExpr {
  std::string_view atom;     // the author's spelling (atoms only), a view into the file's text
  std::vector<SExpr> items;  // lists only
  std::uint32_t begin = 0, end = 0;
  bool is_list = false;

  bool is_atom() const { return !is_list; }
  // An atom written as a variable, `?x`.
  bool is_variable() const { return !is_list && atom.starts_with('?'); }
  // Case-insensitive comparison with a lower-case word.
  bool is(std::string_view lower) const;
  // A list whose first item is an atom equal to `lower` (case-insensitive).
  bool head_is(std::string_view lower) const { return is_list && !items.empty() && items[0].is(lower); }
};

// `; t2r:KEY word word ...` comments: the information the model has and PDDL has not.
struct Pragma {
  std::string key;
  std::vector<std::string> words;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> word_ranges;
  std::string rest;  // the text after the key, trimmed (for free text such as the directive)
  std::uint32_t begin = 0, end = 0;
};

struct Parsed {
  std::vector<SExpr> top;  // top-level expressions
  std::vector<Pragma> pragmas;
};

constexpr std::size_t max_depth = 256;

// Lexes and builds the tree, whose atoms view `file`'s text (which must outlive it). Syntax errors (E150-E152, E550) go
// to `diags`; the tree holds what could be read.
Parsed parse_sexpr(const domain::SourceFilePtr& file, domain::Diagnostics& diags);

}  // namespace t2r::translators::pddl
