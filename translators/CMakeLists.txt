# The translators: text to model and back (the native language, PDDL, plans, scenes, states, LLM replies, ProgPrompt
# programs, the Constraint Statement, SVG pictures).
t2r_folder_library(translators PUBLIC t2r::options t2r::domain PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
target_sources(t2r_translators PRIVATE
  # Reading files (SourceFile, the byte order mark) and loading a problem or a plan by path.
  src/load.cpp
  # Names, arity and argument types with did-you-mean, for every reader below.
  src/literal_resolver.cpp
  # The one JSON reader that keeps positions, shared by JSON plans, LLM replies and scenes.
  src/json_source.cpp
  # The native domain and task languages: lexer, parser, resolver, printer; the Constraint Statement.
  src/native_lexer.cpp
  src/native_parser.cpp
  src/native_domain_parser.cpp
  src/native_task_parser.cpp
  src/native_resolver.cpp
  src/native_printer.cpp
  src/constraint_statement.cpp
  # PDDL: S-expressions to an AST per section, resolvers over the builders, the writer.
  src/pddl_lexer.cpp
  src/pddl_read.cpp
  src/pddl_domain_resolver.cpp
  src/pddl_action_resolver.cpp
  src/pddl_formula.cpp
  src/pddl_problem_resolver.cpp
  src/pddl_writer.cpp
  # Plans in every format (text steps, JSON) and their resolution against a task; the plan writer.
  src/plan_reader.cpp
  src/plan_steps.cpp
  src/plan_json.cpp
  src/plan_compact.cpp
  src/plan_resolve.cpp
  src/plan_writer.cpp
  # LLM reply -> plan: the final plan in free text (Markdown, JSON, lists, prose), resolved; ProgPrompt programs.
  src/reply_parser.cpp
  src/reply_lines.cpp
  src/reply_steps.cpp
  src/reply_names.cpp
  src/reply_json.cpp
  src/program_reader.cpp
  # A world state as a list of true atoms (t2r plan --from-state).
  src/state_text.cpp
  # Scenes: the reader (only scene_geometry_check.cpp includes Boost.Geometry, header-only) and the SVG renderer.
  src/scene_json.cpp
  src/scene_json_syntax.cpp
  src/scene_reader.cpp
  src/scene_geometry_check.cpp
  src/scene_svg.cpp
  src/scene_svg_parts.cpp
  # The learned baseline's model file (t2r learn, t2r bench --learned-model).
  src/learned_model_json.cpp
)
target_include_directories(t2r_translators SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
