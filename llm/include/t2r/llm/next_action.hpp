// Reading a closed-loop method's reply (Inner Monologue, CAPE): the one next action, or that the model is done.
//
// Overview: a reply that begins with "Done" (in any case, after spaces, `*`, backticks, `>` and quotes) says the task
// is done. Otherwise the reply parser (translators/reply_parser.hpp) finds the plan in it and its first step is the
// next action; a reply whose plan has no step names no action, which the methods take as done as well. A reply the
// parser cannot read is a problem the methods send back to the model in plain sentences. The methods
// (LlmMethod::ask_next_action) and `t2r llm answer` read replies with this one function.
//
//   auto n = read_next_action(reply_text, grounded.task());
//   if (n.kind == NextActionReply::Kind::Action) run(n.action);
//   else if (!n.done()) send_back(n.problem);
#pragma once

#include <string>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/engine/validator.hpp"

namespace t2r::llm {

struct NextActionReply {
  enum class Kind {
    SaysDone,       // the reply begins with "Done"
    NamesNoAction,  // a plan without steps: taken as done
    Action,         // the first step of its plan
    Unreadable,     // the parser found no plan, or names the task does not have
  };
  Kind kind = Kind::Unreadable;
  engine::ActionCall action;        // Action
  domain::SourceRange range;        // Action: where the step is written in the reply
  std::string problem;              // Unreadable: the parser's errors in plain sentences, for the model
  domain::Diagnostics diagnostics;  // everything the parser found, warnings included
  bool done() const { return kind == Kind::SaysDone || kind == Kind::NamesNoAction; }
};

// `reply` as the model wrote it; positions and diagnostics point into a source named "reply" holding it.
NextActionReply read_next_action(const std::string& reply, const domain::Task& task);

}  // namespace t2r::llm
