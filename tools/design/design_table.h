#pragma once
// How imp_design shows the check's rows: an aligned table, or one JSON object.

#include <cstdio>
#include <string>
#include <vector>

#include "imp/design_check.h"
#include "imp/impedance_law.h"
#include "imp/json/json.h"

namespace imp::tools {

/// "condition  value  limit  margin  pass/FAIL  note", one row each, under a heading.
void PrintCheckTable(std::FILE* out, const Law& law, double h_s, const std::vector<CheckRow>& rows);

/// {"config", "law", "label", "params", "h_s", "pass", "rows": [{"name", "condition", "value",
/// "limit", "margin", "pass", "note"}...], "check_time_s"} (NaN as null).
Json CheckJson(const std::string& config, const Law& law, double h_s,
               const std::vector<CheckRow>& rows, double check_time_s);

/// True if every row passes.
bool AllPass(const std::vector<CheckRow>& rows);

}  // namespace imp::tools
