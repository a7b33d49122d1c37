// libFuzzer target for the native domain and task languages: any bytes must give a model or diagnostics, never a
// crash, hang or sanitizer report. The input is split at the first "\n%%\n": the first part is parsed as a domain,
// the rest as a task over it (or over a fixed small domain when the first part does not parse). Accepted models are
// printed and parsed again, which must succeed and reach the same text (the printer's fixed point).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "t2r/translators/constraint_statement.hpp"
#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/native_printer.hpp"

namespace {

using namespace t2r;

const domain::DomainPtr& fallback_domain() {
  static domain::DomainPtr d = [] {
    auto r = translators::parse_native_domain(domain::make_source("f.t2r", R"(domain kitchen
Fruit = {Apple, Pear}
Pickable = {Fruit, Mug}
Receptacle = {Fridge, Mug}
category Robot
constant Robot1: Robot
Pickable(Pick)
predicate holding(x: Pickable)
predicate handempty
predicate in(x: Pickable, r: Receptacle)
operation Pick(x: Pickable, r: Receptacle)
  requires in(x, r), handempty
  effects holding(x), not in(x, r), not handempty
          forall y: Pickable when in(y, r), y != x: holding(y)
)"));
    if (!r.ok()) std::abort();  // the fixed domain must parse
    return r.value();
  }();
  return d;
}

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t split = text.find("\n%%\n");
  std::string domain_text = split == std::string::npos ? text : text.substr(0, split);
  std::string task_text = split == std::string::npos ? text : text.substr(split + 4);

  auto d = translators::parse_native_domain(domain::make_source("fuzz.t2r", domain_text));
  (void)domain::render(d.diagnostics());
  domain::DomainPtr dom = d.ok() ? d.value() : fallback_domain();
  if (d.ok()) {
    std::string printed = translators::print_native_domain(*dom);
    auto again = translators::parse_native_domain(domain::make_source("printed.t2r", printed));
    // Names the lexer accepts are printable, so the printed text must parse and be a fixed point.
    check(again.ok());
    check(translators::print_native_domain(*again.value()) == printed);
    (void)translators::render_constraint_statement(*dom);
  }
  auto t = translators::parse_native_task(domain::make_source("fuzz.task", task_text), dom);
  (void)domain::render(t.diagnostics());
  if (t.ok()) {
    std::string printed = translators::print_native_task(*t.value());
    auto again = translators::parse_native_task(domain::make_source("printed.task", printed), dom);
    check(again.ok());
    check(translators::print_native_task(*again.value()) == printed);
    (void)translators::render_constraint_statement(*dom, t.value().get());
  }
  return 0;
}
