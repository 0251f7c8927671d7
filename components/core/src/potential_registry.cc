#include "imp/potential_registry.h"

#include <deque>

#include "imp/error.h"

namespace imp {
namespace potentials {
// One factory per file of src/potentials/.
std::shared_ptr<const Potential> MakeQuadratic(const ConfigNode* params);
std::shared_ptr<const Potential> MakeLnCosh(const ConfigNode* params);
std::shared_ptr<const Potential> MakeSaturated(const ConfigNode* params);
std::shared_ptr<const Potential> MakePseudoHuber(const ConfigNode* params);
std::shared_ptr<const Potential> MakeAxisBlend(const ConfigNode* params);
}  // namespace potentials

namespace {

// The shipped laws, one registration line each (docs/design.md, "Adding a potential").
std::deque<LawEntry> ShippedLaws() {
  using namespace potentials;
  return {
      {"pd", "PD (23)", MakeQuadratic, true},
      {"tanhd", "Tanh-D (24)", MakeLnCosh, true},
      {"hogan", "Hogan (25)", nullptr, true},
      {"sat_pd", "Saturated PD", MakeSaturated},
      {"pseudo_huber", "Pseudo-Huber", MakePseudoHuber},
      {"blend", "Axis blend", MakeAxisBlend},
  };
}

// Entries keep their address when later ones are added (FindLaw hands out pointers).
std::deque<LawEntry>& Registry() {
  static std::deque<LawEntry> laws = ShippedLaws();
  return laws;
}

}  // namespace

void RegisterLaw(const LawEntry& entry) {
  if (entry.name.empty() || entry.name.size() > 31) {
    throw Error("law name '" + entry.name + "' must have 1 to 31 characters");
  }
  if (FindLaw(entry.name) != nullptr) {
    throw Error("law '" + entry.name + "' is registered already");
  }
  Registry().push_back(entry);
}

const LawEntry* FindLaw(const std::string& name) {
  for (const LawEntry& e : Registry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const std::deque<LawEntry>& RegisteredLaws() { return Registry(); }

std::string LawNameList() {
  const std::deque<LawEntry>& laws = Registry();
  std::string list;
  for (std::size_t i = 0; i < laws.size(); ++i) {
    if (i > 0) list += i + 1 == laws.size() ? " or " : ", ";
    list += laws[i].name;
  }
  return list;
}

std::vector<std::string> PaperLawNames() {
  std::vector<std::string> names;
  for (const LawEntry& e : Registry()) {
    if (e.in_paper) names.push_back(e.name);
  }
  return names;
}

}  // namespace imp
