#include "record/topic_filter.h"

#include "imp/error.h"
#include "runtime/cli.h"

namespace imp::record {

bool WildcardMatch(const std::string& pattern, const std::string& text) {
  // Greedy matching with backtracking to the last '*': linear in practice, no recursion.
  std::size_t p = 0, t = 0, star = std::string::npos, resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<std::string> SplitPatterns(const std::string& list, const std::string& option) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma - start);
    if (item.empty()) throw Error(option + ": empty pattern in '" + list + "'");
    out.push_back(item);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::vector<contract::TopicInfo> SelectTopics(const std::vector<std::string>& allow,
                                              const std::vector<std::string>& block) {
  for (const std::string& pattern : allow) {
    bool any = false;
    for (const contract::TopicInfo& t : contract::AllTopics())
      any = any || WildcardMatch(pattern, t.name);
    if (!any) throw Error("--allow: pattern '" + pattern + "' matches no topic of the system");
  }
  std::vector<contract::TopicInfo> out;
  for (const contract::TopicInfo& t : contract::AllTopics()) {
    bool allowed = allow.empty();
    for (const std::string& pattern : allow) allowed = allowed || WildcardMatch(pattern, t.name);
    bool blocked = false;
    for (const std::string& pattern : block) blocked = blocked || WildcardMatch(pattern, t.name);
    if (allowed && !blocked) out.push_back(t);
  }
  if (out.empty()) throw Error("--allow/--block leave no topic to record");
  return out;
}

void AddTopicOptions(CLI::App& app, std::vector<std::string>& allow,
                     std::vector<std::string>& block) {
  runtime::AddRepeatable(
      app, "--allow",
      [&allow](const std::string& v) {
        for (auto& p : SplitPatterns(v, "--allow")) allow.push_back(p);
      },
      "only topics matching one of these patterns (comma-separated, '*' matches anything; "
      "repeatable; default: every topic of the system)");
  runtime::AddRepeatable(
      app, "--block",
      [&block](const std::string& v) {
        for (auto& p : SplitPatterns(v, "--block")) block.push_back(p);
      },
      "never topics matching these patterns (repeatable)");
}

}  // namespace imp::record
