#include "design/design_table.h"

#include <algorithm>

namespace imp::tools {

bool AllPass(const std::vector<CheckRow>& rows) {
  return std::all_of(rows.begin(), rows.end(), [](const CheckRow& r) { return r.pass; });
}

void PrintCheckTable(std::FILE* out, const Law& law, double h_s,
                     const std::vector<CheckRow>& rows) {
  const std::string params = law.potential ? law.potential->Parameters() : "";
  std::fprintf(out, "design check: law %s (%s)%s%s, h = %g s\n", law.name.c_str(),
               law.label.c_str(), params.empty() ? "" : ", ", params.c_str(), h_s);
  std::fprintf(out, "%-20s %-64s %12s %12s %10s %-4s  %s\n", "row", "condition", "value", "limit",
               "margin", "", "note");
  for (const CheckRow& r : rows) {
    std::fprintf(out, "%-20s %-64s %12.5g %12.5g %10.3g %-4s  %s\n", r.name.c_str(),
                 r.condition.c_str(), r.value, r.limit, r.margin, r.pass ? "pass" : "FAIL",
                 r.note.c_str());
  }
  std::fprintf(out, "%s\n", AllPass(rows) ? "all conditions hold" : "a condition fails");
}

Json CheckJson(const std::string& config, const Law& law, double h_s,
               const std::vector<CheckRow>& rows, double check_time_s) {
  Json j;
  j["config"] = config;
  j["law"] = law.name;
  j["label"] = law.label;
  j["params"] = law.potential ? law.potential->Parameters() : "";
  j["h_s"] = h_s;
  j["pass"] = AllPass(rows);
  j["rows"] = Json::array();
  for (const CheckRow& r : rows) {
    Json row;
    row["name"] = r.name;
    row["condition"] = r.condition;
    row["value"] = r.value;
    row["limit"] = r.limit;
    row["margin"] = r.margin;
    row["pass"] = r.pass;
    row["note"] = r.note;
    j["rows"].push_back(std::move(row));
  }
  j["check_time_s"] = check_time_s;
  return j;
}

}  // namespace imp::tools
