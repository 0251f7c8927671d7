#pragma once
// Topic selection of imp_record and imp_live: --allow and --block lists of patterns where '*'
// matches any run of characters (including '/').

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "imp/contract/topic_table.h"

namespace imp::record {

/// Whether `text` matches `pattern` ('*' = any run of characters, everything else literal).
bool WildcardMatch(const std::string& pattern, const std::string& text);

/// Splits "a,b,c" into patterns; empty items are an error (imp::Error naming `option`).
std::vector<std::string> SplitPatterns(const std::string& list, const std::string& option);

/// The topics of contract::AllTopics() that match an allow pattern (all if `allow` is empty) and no
/// block pattern. Throws imp::Error if an allow pattern matches no topic, or nothing is left.
std::vector<contract::TopicInfo> SelectTopics(const std::vector<std::string>& allow,
                                              const std::vector<std::string>& block);

/// Declares --allow and --block on `app` (repeatable, comma-separated): their patterns are
/// appended to `allow` and `block` while parsing.
void AddTopicOptions(CLI::App& app, std::vector<std::string>& allow,
                     std::vector<std::string>& block);

}  // namespace imp::record
