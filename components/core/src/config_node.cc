#include "imp/config_node.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "imp/error.h"
#include "imp/regular_file.h"

namespace imp {
namespace {

constexpr std::uint64_t kMaxFileBytes = 1 << 20;  ///< A configuration file is a few kB.

/// Notes where each document of a YAML stream starts; ignores the rest of the events.
class DocumentStarts : public YAML::EventHandler {
 public:
  YAML::Mark last;  ///< Where the latest document started.
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// The number of documents in `text`, counted up to two, and where the second starts. Not
/// YAML::LoadAll: yaml-cpp 0.7's loop over documents never ends on some malformed tails
/// (fuzz_system_config found three such files), and a second document is refused anyway.
int CountDocumentsUpToTwo(const std::string& text, YAML::Mark* second) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  int count = 0;
  while (count < 2 && parser.HandleNextDocument(starts)) ++count;
  *second = starts.last;
  return count;
}

std::string Location(const std::string& file, const YAML::Mark& mark) {
  std::ostringstream s;
  s << file;
  if (mark.line >= 0) s << ":" << mark.line + 1 << ":" << mark.column + 1;
  return s.str();
}

// The text of a mapping key; a key that is itself a sequence or mapping ("? [a, b]: 1") is
// refused rather than letting yaml-cpp throw its own exception type.
std::string KeyText(const std::string& file, const std::string& path, const YAML::Node& key) {
  if (!key.IsScalar()) {
    throw Error(Location(file, key.Mark()) + ": " + (path.empty() ? "" : path + ": ") +
                "keys must be plain names");
  }
  return key.Scalar();
}

// 1-based line of the "---" that starts the second document of `text`, or 0 if there is none
// (a document after "..." may begin without one).
int SecondDocumentMarkerLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool content = false;  // a first document without its own "---" has begun
  int markers = 0;
  for (int number = 1; std::getline(in, line); ++number) {
    const bool marker = line.rfind("---", 0) == 0 && (line.size() == 3 || line[3] == ' ');
    if (marker && (content || ++markers == 2)) return number;
    const auto first = line.find_first_not_of(" \t");
    if (!marker && first != std::string::npos && line[first] != '#' && line[first] != '%') {
      content = content || markers == 0;
    }
  }
  return 0;
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

ConfigNode ConfigNode::LoadFile(const std::string& path) {
  // Only regular files of sane size: a path such as /dev/zero must not hang the process.
  return LoadString(ReadRegularFile(path, kMaxFileBytes), path);
}

ConfigNode ConfigNode::LoadString(const std::string& text, const std::string& name) {
  YAML::Node root;
  YAML::Mark second;
  int documents = 0;
  try {
    root = YAML::Load(text);
    documents = CountDocumentsUpToTwo(text, &second);
  } catch (const YAML::Exception& e) {  // ParserException and the rarer others alike
    throw Error(Location(name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  // A second document ("---" and more) would be silently ignored by a single-document load.
  if (documents > 1) {
    // At its "---" when it has one; yaml-cpp places an empty document after it.
    const int marker = SecondDocumentMarkerLine(text);
    const std::string where = marker > 0         ? name + ":" + std::to_string(marker) + ":1"
                              : second.line >= 0 ? Location(name, second)
                                                 : name;
    throw Error(where + ": a second YAML document: a configuration file holds exactly one");
  }
  ConfigNode n(root, std::make_shared<const std::string>(name), "");
  if (!root.IsMap()) {
    // An empty document has no position of its own: it is wrong from its first line.
    if (root.Mark().line < 0)
      throw Error(name + ":1:1: the document must be a mapping of sections");
    n.Fail("the document must be a mapping of sections");
  }
  return n;
}

std::string ConfigNode::Where() const {
  const std::string loc = Location(*file_, node_.Mark());
  return path_.empty() ? loc : loc + ": " + path_;
}

void ConfigNode::Fail(const std::string& reason) const { throw Error(Where() + ": " + reason); }

ConfigNode ConfigNode::Child(const YAML::Node& n, const std::string& key) const {
  return ConfigNode(n, file_, path_.empty() ? key : path_ + "." + key);
}

bool ConfigNode::Has(const std::string& key) const { return node_.IsMap() && node_[key]; }

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) Fail("expected a mapping containing '" + key + "'");
  const YAML::Node child = node_[key];
  if (!child) Fail("missing key '" + key + "'");
  if (child.IsNull()) {
    // A null node has no useful position of its own: report the line of its key.
    for (const auto& kv : node_) {
      if (KeyText(*file_, path_, kv.first) == key) {
        const std::string at = path_.empty() ? key : path_ + "." + key;
        throw Error(Location(*file_, kv.first.Mark()) + ": " + at + ": missing value");
      }
    }
  }
  return Child(child, key);
}

std::optional<ConfigNode> ConfigNode::Find(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return (*this)[key];
}

void ConfigNode::AllowOnly(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) Fail("expected a mapping");
  std::vector<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = KeyText(*file_, path_, kv.first);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      throw Error(Location(*file_, kv.first.Mark()) + ": " + (path_.empty() ? "" : path_ + ": ") +
                  "key '" + key + "' given twice");
    }
    seen.push_back(key);
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
    throw Error(Location(*file_, kv.first.Mark()) + ": " + (path_.empty() ? "" : path_ + ": ") +
                "unknown key '" + key + "' (allowed: " + list + ")");
  }
}

std::string ConfigNode::Scalar(const char* expected) const {
  if (!node_.IsScalar()) Fail(std::string("expected ") + expected);
  return node_.Scalar();
}

double ConfigNode::AsDouble() const {
  const std::string text = Scalar("a number");
  double v = 0;
  if (!YAML::convert<double>::decode(node_, v)) Fail("expected a number, got '" + text + "'");
  if (!std::isfinite(v)) Fail("expected a finite number, got '" + text + "'");
  return v;
}

int ConfigNode::AsInt() const {
  const std::string text = Scalar("an integer");
  int v = 0;
  if (!YAML::convert<int>::decode(node_, v)) Fail("expected an integer, got '" + text + "'");
  return v;
}

bool ConfigNode::AsBool() const {
  const std::string text = Scalar("true or false");
  bool v = false;
  if (!YAML::convert<bool>::decode(node_, v)) Fail("expected true or false, got '" + text + "'");
  return v;
}

std::string ConfigNode::AsString() const { return Scalar("a string"); }

ConfigNode ConfigNode::At(size_t index) const {
  if (!node_.IsSequence() || index >= node_.size()) Fail("expected a sequence");
  return ConfigNode(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

Vec2 ConfigNode::AsVec2() const {
  if (!node_.IsSequence() || node_.size() != 2) Fail("expected a sequence of 2 numbers");
  return {At(0).AsDouble(), At(1).AsDouble()};
}

Mat2 ConfigNode::AsMat2() const {
  if (!node_.IsSequence() || node_.size() != 2) {
    Fail("expected [a, b] (diagonal) or [[a, b], [c, d]]");
  }
  if (node_[0].IsScalar()) return AsVec2().asDiagonal();
  Mat2 m;
  m.row(0) = At(0).AsVec2().transpose();
  m.row(1) = At(1).AsVec2().transpose();
  return m;
}

double ConfigNode::GetDouble(const std::string& key, double fallback) const {
  return Has(key) ? (*this)[key].AsDouble() : fallback;
}
int ConfigNode::GetInt(const std::string& key, int fallback) const {
  return Has(key) ? (*this)[key].AsInt() : fallback;
}
bool ConfigNode::GetBool(const std::string& key, bool fallback) const {
  return Has(key) ? (*this)[key].AsBool() : fallback;
}
std::string ConfigNode::GetString(const std::string& key, const std::string& fallback) const {
  return Has(key) ? (*this)[key].AsString() : fallback;
}
Vec2 ConfigNode::GetVec2(const std::string& key, const Vec2& fallback) const {
  return Has(key) ? (*this)[key].AsVec2() : fallback;
}
Mat2 ConfigNode::GetMat2(const std::string& key, const Mat2& fallback) const {
  return Has(key) ? (*this)[key].AsMat2() : fallback;
}

}  // namespace imp
