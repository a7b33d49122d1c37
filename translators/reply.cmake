# LLM reply -> plan: finding the final plan in free text (Markdown, JSON, lists, prose) and resolving it; reading a
# ProgPrompt plan program with its asserts.
target_sources(t2r_translators PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/reply_parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/reply_names.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/reply_steps.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/reply_lines.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/reply_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/program_reader.cpp
)
