#include <catch2/catch.hpp>

#include "t2r/translators/native_lexer.hpp"
#include "t2r_test/native_fixtures.hpp"

using namespace t2r::translators;
using t2r::domain::make_source;
using t2r_test::Finding;
using t2r_test::findings;

TEST_CASE("the lexer records kinds, positions and line starts") {
  auto lx = lex_native(make_source("a.t2r", "domain k  # comment\n  Fruit = {Apple, Pear}\nx != y: \"a\\\"b\"\n"));
  REQUIRE(lx.diagnostics.empty());
  const auto& t = lx.tokens;
  REQUIRE(t.size() == 15);
  CHECK(t[0].text == "domain");
  CHECK(t[0].line_start);
  CHECK_FALSE(t[1].line_start);
  CHECK(t[2].text == "Fruit");
  CHECK(t[2].line == 2);
  CHECK(t[2].column == 3);
  CHECK(t[2].line_start);
  CHECK(t[3].kind == TokenKind::Equals);
  CHECK(t[4].kind == TokenKind::LBrace);
  CHECK(t[6].kind == TokenKind::Comma);
  CHECK(t[8].kind == TokenKind::RBrace);
  CHECK(t[9].line_start);
  CHECK(t[10].kind == TokenKind::NotEquals);
  CHECK(t[12].kind == TokenKind::Colon);
  CHECK(t[13].kind == TokenKind::String);
  CHECK(t[13].value == "a\"b");
  CHECK(t[14].kind == TokenKind::End);
  CHECK(t[14].begin == 59);
}

TEST_CASE("names may contain digits, '_' and '-', numbers are decimal") {
  auto lx = lex_native(make_source("a", "at-robby Apple_2 _x 42"));
  REQUIRE(lx.diagnostics.empty());
  CHECK(lx.tokens[0].text == "at-robby");
  CHECK(lx.tokens[1].text == "Apple_2");
  CHECK(lx.tokens[2].text == "_x");
  CHECK(lx.tokens[3].kind == TokenKind::Number);
  CHECK(lx.tokens[3].number == 42);
  CHECK(is_native_identifier("at-robby"));
  CHECK_FALSE(is_native_identifier("2apples"));
  CHECK_FALSE(is_native_identifier("a.b"));
  CHECK_FALSE(is_native_identifier(""));
}

TEST_CASE("lexical errors are collected and lexing goes on") {
  auto lx = lex_native(make_source("a", "a ; b\n\"open\nc \x01\x02 d 2apples 99999999999 \"x\\q\""));
  CHECK(findings(lx.diagnostics) ==
        std::vector<Finding>{
            {"E120", "1:3", "unexpected character ';'"},
            {"E121", "2:1", "unterminated string: a string must end with '\"' on the same line"},
            {"E120", "3:3", "unexpected character byte 0x01"},
            {"E120", "3:8", "'2apples' is not a name: names start with a letter or '_'"},
            {"E124", "3:16", "number '99999999999' is too large (at most 4294967295)"},
            {"E121", "3:30", "unknown escape '\\q' in string (use \\\" \\\\ or \\n)"},
        });
  std::vector<std::string> names;
  for (const auto& t : lx.tokens)
    if (t.kind == TokenKind::Identifier) names.push_back(std::string(t.text));
  CHECK(names == std::vector<std::string>{"a", "b", "c", "d"});
  CHECK(lx.tokens.back().kind == TokenKind::End);
}
