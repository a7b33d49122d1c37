// The pretty-printer of the native domain and task languages.
//
// Overview: writes a Domain or Task back out in the native language (docs/language.md), whatever it was read from
// (native, PDDL, built in code). Parsing the output gives an equal model, and printing that model again gives the
// same text (print∘parse∘print = print), so printed files can be checked in and regenerated.
//
//   std::string text = t2r::translators::print_native_domain(*domain);
//   auto again = t2r::translators::parse_native_domain(t2r::domain::make_source("k.t2r", text));  // equal model
//
// Names are written as they are spelled in the model; a name that is not a native identifier (see
// is_native_identifier) makes the output unparsable, which the convert command reports. Native conditions are
// conjunctions and native costs constants: a domain with ADL formulas (Domain::has_formulas) or cost functions has no
// native form, and the convert command refuses it by name before printing.
#pragma once

#include <string>

#include "t2r/domain/domain.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators {

std::string print_native_domain(const domain::Domain& domain);
std::string print_native_task(const domain::Task& task);

// `"text"` with `"`, `\` and line breaks escaped as the lexer expects.
std::string quote_native_string(const std::string& text);

}  // namespace t2r::translators
