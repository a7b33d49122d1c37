// Names in replies: the normal form that makes "Toggle_On" and "toggle on" the same, and the task's names by it.
#include <utility>

#include "reply_reading.hpp"

namespace t2r::translators::reply_reading {

namespace {

constexpr std::array<std::string_view, 24> stop_words = {
    "the", "a",    "an", "from", "to",  "in",  "into", "on",    "onto",   "with", "of",   "at",
    "up",  "down", "it", "them", "its", "and", "then", "using", "inside", "by",   "that", "this"};
constexpr std::array<std::string_view, 12> filler_words = {"then", "next", "first",  "finally", "and", "now",
                                                           "i",    "will", "should", "robot",   "we",  "lastly"};

template <std::size_t N>
bool in_list(const std::array<std::string_view, N>& list, std::string_view normed) {
  return std::find(list.begin(), list.end(), normed) != list.end();
}

}  // namespace

std::string norm(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); i += step(s, i)) {
    if (alnum(s[i]))
      out.push_back(domain::to_lower(s[i]));
    else if (damaged(s, i))
      out.push_back(s[i]);
  }
  return out;
}

bool starts_with_ci(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && domain::equals_lower(s.substr(0, prefix.size()), prefix);
}

bool is_stop_word(std::string_view normed) { return in_list(stop_words, normed); }
bool is_filler_word(std::string_view normed) { return in_list(filler_words, normed); }

Names::Names(const domain::Task& task) {
  const auto& d = task.domain();
  for (const auto& s : d.schemas()) {
    m_ops.emplace(norm(s.name), Op{s.name, s.params.size()});
  }
  static const std::array<std::pair<std::string_view, std::string_view>, 22> aliases = {{
      {"pickup", "pick"},
      {"pickupobject", "pick"},
      {"grab", "pick"},
      {"take", "pick"},
      {"putobject", "put"},
      {"place", "put"},
      {"putdown", "put"},
      {"openobject", "open"},
      {"closeobject", "close"},
      {"toggleobjecton", "toggleon"},
      {"turnon", "toggleon"},
      {"switchon", "toggleon"},
      {"toggleobjectoff", "toggleoff"},
      {"turnoff", "toggleoff"},
      {"switchoff", "toggleoff"},
      {"sliceobject", "slice"},
      {"cut", "slice"},
      {"navigate", "goto"},
      {"navigateto", "goto"},
      {"moveto", "goto"},
      {"walkto", "goto"},
      {"goto", "goto"},
  }};
  for (const auto& [alias, target] : aliases) {
    auto it = m_ops.find(std::string(target));
    if (it != m_ops.end() && !m_ops.count(std::string(alias))) m_aliases.emplace(alias, it->second);
  }
  for (const auto& o : task.objects()) m_objects.emplace(norm(o.name), o.name);
}

const Names::Op* Names::op(const std::string& normed) const {
  auto it = m_ops.find(normed);
  if (it != m_ops.end()) return &it->second;
  auto a = m_aliases.find(normed);
  return a == m_aliases.end() ? nullptr : &a->second;
}

const std::string* Names::object(const std::string& normed) const {
  auto it = m_objects.find(normed);
  return it == m_objects.end() ? nullptr : &it->second;
}

}  // namespace t2r::translators::reply_reading
