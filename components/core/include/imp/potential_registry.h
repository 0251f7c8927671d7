#pragma once
// The registry of control laws by name: every potential of the design tool (eq. 18) and Hogan's
// comparison law (25). It is the only list of laws: configuration, command lines, messages and
// reports take the names from here.

#include <deque>
#include <string>
#include <vector>

#include "imp/potential.h"

namespace imp {

/// One registered law: its name (configuration, --law, ControllerState.law), a label for tables
/// and plots, and how to make its potential (null `make`: Hogan's law, no potential).
struct LawEntry {
  std::string name;
  std::string label;
  PotentialFactory make = nullptr;
  bool in_paper = false;  ///< One of the three laws of the paper's experiment (§4, Table 3).
};

/// Adds a law; throws imp::Error if the name is empty, longer than 31 characters (the message's
/// bound) or already taken. The shipped laws are registered before the first lookup.
void RegisterLaw(const LawEntry& entry);
/// The entry named `name`, or null.
const LawEntry* FindLaw(const std::string& name);
/// Every registered law in registration order (the paper's pd, tanhd first, hogan among them).
const std::deque<LawEntry>& RegisteredLaws();
/// "pd, tanhd, ... or hogan", for error messages and --help.
std::string LawNameList();
/// The names of the laws the paper compares (pd, tanhd, hogan): what `--law all` runs.
std::vector<std::string> PaperLawNames();

}  // namespace imp
