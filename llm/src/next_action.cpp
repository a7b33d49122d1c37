#include "t2r/llm/next_action.hpp"

#include <string>

#include "llm_method.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace t2r::llm {

namespace {

bool says_done(const std::string& reply) {
  std::string l = domain::to_lower(reply);
  std::size_t b = l.find_first_not_of(" \t\r\n*`>\"'");
  return b != std::string::npos && l.compare(b, 4, "done") == 0;
}

}  // namespace

NextActionReply read_next_action(const std::string& reply, const domain::Task& task) {
  NextActionReply n;
  if (says_done(reply)) {
    n.kind = NextActionReply::Kind::SaysDone;
    return n;
  }
  auto parsed = translators::parse_reply(domain::make_source("reply", reply), task);
  n.diagnostics = parsed.diagnostics();
  if (!parsed) {
    n.problem = detail::plain(parsed.diagnostics());
    return n;
  }
  if (parsed->plan.steps.empty()) {
    n.kind = NextActionReply::Kind::NamesNoAction;
    return n;
  }
  const auto& step = parsed->plan.steps.front();
  n.kind = NextActionReply::Kind::Action;
  n.action = {step.schema, step.args};
  n.range = step.range;
  return n;
}

}  // namespace t2r::llm
