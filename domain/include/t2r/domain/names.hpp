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

std::string to_lower(std::string_view s);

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
