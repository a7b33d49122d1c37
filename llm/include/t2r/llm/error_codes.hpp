// The LLM layer's stable diagnostic codes (docs/error-codes.md: LLM access, prompts), each named once.
//
// Overview: a failed exchange carries its code in ChatResult::code (chat.hpp), a bad flag or configuration in a
// Diagnostic; both are spelled with these constants, so a search for a name finds every place that reports it.
//
//   return make_failure(ChatStatus::BadResponse, codes::bad_response, "the reply has no choices");
//   if (r.code == codes::config_error) ...
#pragma once

namespace t2r::llm::codes {

inline constexpr const char* connect_failed = "E701";     // cannot connect, or the connection closed before the reply
inline constexpr const char* timed_out = "E702";          // no complete reply within --timeout / --connect-timeout
inline constexpr const char* unauthorized = "E703";       // 401 or 403
inline constexpr const char* not_found = "E704";          // 404: the model or the path
inline constexpr const char* rejected = "E705";           // another 4xx
inline constexpr const char* rate_limited = "E706";       // 429 after the retries, or a long Retry-After
inline constexpr const char* server_error = "E707";       // 5xx, 408 or 409 after the retries
inline constexpr const char* bad_response = "E708";       // a 2xx reply we cannot read
inline constexpr const char* truncated = "E709";          // cut at the token limit
inline constexpr const char* refused = "E710";            // a refusal or a content filter
inline constexpr const char* replay_miss = "E711";        // --llm replay: no recorded reply
inline constexpr const char* config_error = "E712";       // the configuration cannot work
inline constexpr const char* bad_flag = "E713";           // a bad LLM flag or environment value
inline constexpr const char* cannot_serve = "E714";       // t2r llm serve-oracle cannot listen
inline constexpr const char* bad_mistakes = "E715";       // --mistakes PROFILE is not a readable profile
inline constexpr const char* unknown_method = "E716";     // make_llm_method: no LLM method of that name
inline constexpr const char* prompt_unreadable = "E720";  // a prompt template or demonstration cannot be read
inline constexpr const char* key_over_http = "W701";      // the API key would travel over plain http

}  // namespace t2r::llm::codes
