// Case-insensitive name tables.
//
// Names keep the spelling the author gave (`Apple_2`), but lookups ignore case, because PDDL is case-insensitive and
// LLMs write `apple`, `Apple` and `APPLE` for the same object. Two names that differ only in case are duplicates.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace t2r::domain {

// ASCII case folding: the one rule behind every case-insensitive comparison of names, keywords and words.
constexpr char to_lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }
std::string to_lower(std::string_view s);
// `s` is `lower` (a word in lower case) in any case: `:Init` and `:INIT` are ":init".
bool equals_lower(std::string_view s, std::string_view lower);

template <class IdT>
class NameTable {
 public:
  // Returns false (and changes nothing) when the name exists already.
  bool insert(std::string_view name, IdT id) { return m_map.emplace(to_lower(name), id).second; }
  IdT find(std::string_view name) const {
    auto it = m_map.find(to_lower(name));
    return it == m_map.end() ? IdT::none() : it->second;
  }
  std::size_t size() const { return m_map.size(); }

 private:
  std::unordered_map<std::string, IdT> m_map;
};

}  // namespace t2r::domain
