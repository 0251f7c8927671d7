#pragma once
// The system configuration file (deploy/config/*.yaml) as every process reads it: one YAML
// document with a section per component. Each process checks what all of them share — the
// syntax, the section names, `timing:` — and then loads only its own section(s) with the loader
// that lives with it, so that a bad value in another process's section does not stop it.

#include <optional>
#include <string>

#include "imp/arm_model.h"
#include "imp/config_node.h"

namespace imp {

/// `timing:`, shared by every process.
struct Timing {
  double h_s = 0.0025;       ///< Control period h [s], `timing.h_s`.
  double duration_s = 10.0;  ///< Task length T_e of (29–30) [s], `timing.duration_s`.
};

/// A loaded system file: its root checked for known section names, `timing:` validated.
class SystemFile {
 public:
  /// Parses `path`; throws imp::Error "file:line:col: key: reason" for a syntax error, an
  /// unknown section or a bad `timing:` value.
  static SystemFile Load(const std::string& path);
  const std::string& path() const { return root_.file(); }
  const ConfigNode& root() const { return root_; }
  const Timing& timing() const { return timing_; }
  /// The section `name` if the file has it (its keys are the owner's to check).
  std::optional<ConfigNode> Section(const std::string& name) const { return root_.Find(name); }
  /// `robot:`, the nominal model (defaults: the CICESE arm), validated on each call.
  TwoLinkParameters LoadRobot() const;

 private:
  explicit SystemFile(ConfigNode root);

  ConfigNode root_;
  Timing timing_;
};

}  // namespace imp
