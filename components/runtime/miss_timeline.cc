#include "runtime/miss_timeline.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "imp/error.h"

namespace imp::runtime {
namespace {

constexpr const char* kMagic = "# imp miss timeline 1";

// `text` as an unsigned decimal number (digits only: no sign, no spaces), or false.
bool ParseCount(const std::string& text, std::uint64_t* value) {
  if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  *value = std::stoull(text);
  return true;
}

}  // namespace

MissTimeline::MissTimeline(std::size_t capacity) : capacity_(capacity) {
  events_.reserve(capacity_);
}

void MissTimeline::Note(std::uint64_t t_ns, std::uint64_t total) {
  if (total <= last_total_) return;
  const std::uint64_t count = total - last_total_;
  last_total_ = total;
  if (events_.size() < capacity_) {
    events_.push_back({t_ns, count});
  } else {
    untimed_ += count;
  }
}

void WriteMissTimeline(const MissTimeline& timeline, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw Error("miss timeline " + path + ": cannot write: " + std::strerror(errno));
  out << kMagic << "\n";
  for (const MissEvent& e : timeline.events()) out << e.t_ns << " " << e.count << "\n";
  out << "untimed " << timeline.untimed() << "\n";
  out.flush();
  if (!out) throw Error("miss timeline " + path + ": write failed: " + std::strerror(errno));
}

MissFile ReadMissTimeline(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("miss timeline " + path + ": cannot read: " + std::strerror(errno));
  const auto bad = [&](int line, const std::string& what) {
    return Error("miss timeline " + path + ":" + std::to_string(line) + ": " + what);
  };
  std::string text;
  int line = 1;
  if (!std::getline(in, text) || text != kMagic) throw bad(line, "not a miss timeline");
  MissFile f;
  while (std::getline(in, text)) {
    ++line;
    const std::size_t space = text.find(' ');
    const std::string first = text.substr(0, space);
    const std::string second = space == std::string::npos ? "" : text.substr(space + 1);
    if (first == "untimed") {
      if (!ParseCount(second, &f.untimed))
        throw bad(line, "expected 'untimed N', got '" + text + "'");
      if (std::getline(in, text)) throw bad(line + 1, "text after the 'untimed' line");
      return f;
    }
    MissEvent e;
    if (!ParseCount(first, &e.t_ns) || !ParseCount(second, &e.count) || e.count == 0)
      throw bad(line, "expected 'T_NS COUNT' (COUNT >= 1), got '" + text + "'");
    if (!f.events.empty() && e.t_ns < f.events.back().t_ns) throw bad(line, "time goes backwards");
    f.events.push_back(e);
  }
  throw bad(line, "truncated: no 'untimed' line (did the process end before writing it?)");
}

}  // namespace imp::runtime
