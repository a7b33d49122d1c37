#include "t2r/translators/state_text.hpp"

#include <cctype>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "literal_resolver.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::translators {

namespace {

using domain::Diagnostics;
using domain::SourceRange;

struct Token {
  std::string text;
  std::uint32_t begin = 0, end = 0;
};

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.'; }

class LineParser {
 public:
  LineParser(const domain::SourceFilePtr& file, std::uint32_t begin, std::uint32_t end)
      : m_file(file), m_text(file->text()), m_pos(begin), m_end(end) {}

  // Splits the line into a predicate name and arguments; false (with a diagnostic) when malformed.
  bool parse(Token& pred, std::vector<Token>& args, Diagnostics& ds) {
    skip_blanks();
    if (m_pos == m_end) return fail(ds, "expected an atom such as 'in(Lettuce, Fridge)'");
    if (m_text[m_pos] == '(') return parse_pddl(pred, args, ds);
    if (!name(pred)) return fail(ds, "expected an atom such as 'in(Lettuce, Fridge)'");
    if (negation(pred, ds)) return false;
    skip_blanks();
    if (m_pos == m_end) return true;
    if (m_text[m_pos] != '(') return fail(ds, fmt::format("expected '(' or the end of the line after '{}'", pred.text));
    ++m_pos;
    skip_blanks();
    if (m_pos < m_end && m_text[m_pos] == ')') {
      ++m_pos;
      return at_end(ds);
    }
    for (;;) {
      skip_blanks();
      Token t;
      if (!name(t)) return fail(ds, "expected an object name");
      args.push_back(t);
      skip_blanks();
      if (m_pos < m_end && m_text[m_pos] == ',') {
        ++m_pos;
        continue;
      }
      if (m_pos < m_end && m_text[m_pos] == ')') {
        ++m_pos;
        return at_end(ds);
      }
      return fail(ds, m_pos == m_end ? fmt::format("missing ')' after the arguments of '{}'", pred.text)
                                     : std::string("expected ',' or ')'"));
    }
  }

 private:
  bool parse_pddl(Token& pred, std::vector<Token>& args, Diagnostics& ds) {
    ++m_pos;
    skip_blanks();
    if (!name(pred)) return fail(ds, "expected a predicate name after '('");
    if (negation(pred, ds)) return false;
    for (;;) {
      skip_blanks();
      if (m_pos < m_end && m_text[m_pos] == ')') {
        ++m_pos;
        return at_end(ds);
      }
      Token t;
      if (!name(t)) return fail(ds, m_pos == m_end ? "missing ')'" : "expected an object name or ')'");
      args.push_back(t);
    }
  }
  bool at_end(Diagnostics& ds) {
    skip_blanks();
    return m_pos == m_end || fail(ds, "unexpected text after the atom (separate atoms with a comma or a new line)");
  }
  bool name(Token& t) {
    t.begin = m_pos;
    while (m_pos < m_end && name_char(m_text[m_pos])) ++m_pos;
    t.end = m_pos;
    t.text = std::string(m_text.substr(t.begin, t.end - t.begin));
    return t.end > t.begin;
  }
  void skip_blanks() {
    while (m_pos < m_end && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\r')) ++m_pos;
  }
  // A state lists the atoms that are true; `not near(Fridge)` or `(not (near fridge))` is a misunderstanding.
  bool negation(const Token& t, Diagnostics& ds) {
    if (!domain::equals_lower(t.text, "not")) return false;
    ds.error("E170", "a state lists the atoms that are true: leave a false atom out",
             SourceRange{m_file, t.begin, t.end});
    return true;
  }
  bool fail(Diagnostics& ds, std::string message) {
    const std::uint32_t at = m_pos;
    ds.error("E170", std::move(message), SourceRange{m_file, at, std::min(at + 1, std::max(m_end, at + 1))});
    return false;
  }

  const domain::SourceFilePtr& m_file;
  std::string_view m_text;
  std::uint32_t m_pos, m_end;
};

}  // namespace

domain::Expected<std::vector<domain::GroundAtom>> read_state_atoms(domain::SourceFilePtr file,
                                                                   const domain::Task& task) {
  Diagnostics ds;
  std::vector<domain::GroundAtom> atoms;
  const std::string& text = file->text();
  // The findings of the other readers under codes of their own (docs/error-codes.md, E240-E243).
  LiteralResolver r(task.domain(), ds,
                    {.unknown = "E240", .arity = "E242", .type = "E243", .arity_names_kind = false, .article = "a "});
  std::uint32_t line_begin = 0;
  while (line_begin <= text.size()) {
    std::size_t nl = text.find('\n', line_begin);
    if (nl == std::string::npos) nl = text.size();
    std::uint32_t line_end = static_cast<std::uint32_t>(nl);
    // Searched within the line only: a search to the end of the text would make a file of many lines quadratic.
    const std::size_t comment = std::string_view(text).substr(line_begin, line_end - line_begin).find_first_of("#;");
    if (comment != std::string_view::npos) line_end = static_cast<std::uint32_t>(line_begin + comment);
    bool blank = true;
    for (std::uint32_t i = line_begin; i < line_end && blank; ++i)
      blank = std::isspace(static_cast<unsigned char>(text[i])) != 0;
    // Several atoms may share a line, separated by commas outside parentheses: `near(Fridge), handempty`.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pieces;
    if (!blank) {
      int depth = 0;
      std::uint32_t from = line_begin;
      for (std::uint32_t i = line_begin; i < line_end; ++i) {
        depth += text[i] == '(' ? 1 : text[i] == ')' ? -1 : 0;
        if (text[i] == ',' && depth <= 0) {
          pieces.emplace_back(from, i);
          from = i + 1;
        }
      }
      pieces.emplace_back(from, line_end);
    }
    for (auto [piece_begin, piece_end] : pieces) {
      Token pred;
      std::vector<Token> args;
      LineParser lp(file, piece_begin, piece_end);
      if (lp.parse(pred, args, ds)) {
        bool ok = true;
        domain::GroundAtom atom;
        atom.predicate = r.predicate(pred.text, SourceRange{file, pred.begin, pred.end});
        if (!atom.predicate.valid()) ok = false;
        for (const Token& a : args) {
          domain::ObjectId o = task.find_object(a.text);
          if (!o.valid()) {
            auto& diag =
                ds.error("E241", fmt::format("unknown object '{}'", a.text), SourceRange{file, a.begin, a.end});
            note_did_you_mean(diag, a.text, task.object_names());
            ok = false;
          }
          atom.args.push_back(o);
        }
        if (atom.predicate.valid()) {
          const Signature sig = r.of(atom.predicate);
          if (!r.arity_fits(sig, args.size(),
                            SourceRange{file, pred.begin, args.empty() ? pred.end : args.back().end})) {
            ok = false;
          } else {
            std::vector<Argument> typed;
            for (std::size_t i = 0; i < args.size(); ++i) {
              const domain::ObjectId o = atom.args[i];
              typed.push_back(o.valid() ? Argument{task.object(o).type, task.object(o).name,
                                                   SourceRange{file, args[i].begin, args[i].end}}
                                        : Argument{});
            }
            ok = r.arguments_fit(sig, typed, TypeMatch::Exact) && ok;
          }
        }
        if (ok) atoms.push_back(std::move(atom));
      }
    }
    if (nl == text.size()) break;
    line_begin = static_cast<std::uint32_t>(nl + 1);
  }
  if (ds.has_errors()) return ds;
  return atoms;
}

}  // namespace t2r::translators
