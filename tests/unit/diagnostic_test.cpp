#include <catch2/catch.hpp>

#include "t2r/domain/diagnostic.hpp"

using namespace t2r::domain;

TEST_CASE("diagnostics render with file:line:column, the line and a caret") {
  auto f = make_source("kitchen.t2r", "domain kitchen\nFruits(Pick, Slice)\n");
  Diagnostic d = make_error("E203", "unknown group 'Fruits'", SourceRange{f, 15, 21});
  d.note("did you mean 'Fruit'?");
  CHECK(render(d) ==
        "kitchen.t2r:2:1: error[E203]: unknown group 'Fruits'\n"
        " 2 | Fruits(Pick, Slice)\n"
        "   | ^~~~~~\n"
        "note: did you mean 'Fruit'?\n");
}

TEST_CASE("line and column are 1-based and survive the end of the text") {
  auto f = make_source("x", "ab\ncd");
  CHECK(f->line_col(0).line == 1);
  CHECK(f->line_col(4).line == 2);
  CHECK(f->line_col(4).column == 2);
  CHECK(f->line_col(1000).line == 2);
  CHECK(f->line_text(2) == "cd");
  CHECK(f->line_text(3).empty());
}

TEST_CASE("suggestions find near misses case-insensitively") {
  std::vector<std::string> names{"Fridge", "Faucet", "Knife", "ButterKnife"};
  CHECK(suggest("fridg", names) == std::vector<std::string>{"Fridge"});
  CHECK(suggest("knif", names).front() == "Knife");
  CHECK(suggest("Zebra", names).empty());
  CHECK(did_you_mean({"A", "B"}) == "did you mean 'A' or 'B'?");
  CHECK(did_you_mean({}).empty());
}
