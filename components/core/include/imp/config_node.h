#pragma once
// Strict, self-locating access to YAML configuration: every error names the file, the line, the
// key path and the reason, and unknown keys are refused rather than ignored.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>

#include "imp/types.h"

namespace imp {

/// A node of a loaded YAML document together with where it came from ("file", "a.b[2].c").
class ConfigNode {
 public:
  /// Parses a regular file of at most 1 MiB; a syntax error or unreadable file throws
  /// imp::Error "file:line:col: ..." (or "file: reason").
  static ConfigNode LoadFile(const std::string& path);
  /// Parses text, reported under `name` in messages.
  static ConfigNode LoadString(const std::string& text, const std::string& name);

  bool Has(const std::string& key) const;
  /// The required child `key`; throws "file:line: <path>: missing key '<key>'".
  ConfigNode operator[](const std::string& key) const;
  std::optional<ConfigNode> Find(const std::string& key) const;
  /// Throws on any key of this mapping not in `allowed` (catches typos such as "Kpp").
  void AllowOnly(std::initializer_list<const char*> allowed) const;

  double AsDouble() const;  ///< A finite number.
  int AsInt() const;
  bool AsBool() const;
  std::string AsString() const;
  Vec2 AsVec2() const;  ///< A sequence of two numbers.
  /// [[a, b], [c, d]], or [a, b] as shorthand for diag(a, b).
  Mat2 AsMat2() const;

  double GetDouble(const std::string& key, double fallback) const;
  int GetInt(const std::string& key, int fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;
  Vec2 GetVec2(const std::string& key, const Vec2& fallback) const;
  Mat2 GetMat2(const std::string& key, const Mat2& fallback) const;

  bool IsSequence() const { return node_.IsSequence(); }
  bool IsMap() const { return node_.IsMap(); }
  size_t size() const { return node_.size(); }
  ConfigNode At(size_t index) const;  ///< Element of a sequence.

  const std::string& file() const { return *file_; }
  const std::string& path() const { return path_; }
  /// "file:line:col: path" for messages about this node.
  std::string Where() const;
  /// Throws imp::Error "<Where()>: <reason>".
  [[noreturn]] void Fail(const std::string& reason) const;

 private:
  ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);
  ConfigNode Child(const YAML::Node& n, const std::string& key) const;
  std::string Scalar(const char* expected) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

}  // namespace imp
