#pragma once
// The text of a checkpoint (docs/wear.md §5): "key value ..." lines after a magic first line,
// ended by an "end" line (a truncated file lacks it). Every double is a C99 hexadecimal float
// (%a), which round-trips exactly; an array is its length, then its values.

#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace wheelset::results {

class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::string_view magic) : text_(magic) { text_ += '\n'; }
  void values(std::string_view key, std::initializer_list<double> v) {
    text_ += key;
    for (double x : v) put(x);
    text_ += '\n';
  }
  void array(std::string_view key, const std::vector<double>& v) {
    text_ += key;
    text_ += ' ';
    text_ += std::to_string(v.size());
    for (double x : v) put(x);
    text_ += '\n';
  }
  void integer(std::string_view key, long v) {
    text_ += key;
    text_ += ' ';
    text_ += std::to_string(v);
    text_ += '\n';
  }
  void text(std::string_view key, std::string_view v) {
    text_ += key;
    text_ += ' ';
    text_ += v;
    text_ += '\n';
  }
  std::string finish() && {
    text_ += "end\n";
    return std::move(text_);
  }

 private:
  void put(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " %a", v);
    text_ += buf;
  }
  std::string text_;
};

// Reads the lines of a checkpoint; every failure throws std::runtime_error("<where>: corrupt
// checkpoint: <why>").
class CheckpointReader {
 public:
  // `magics`: the first lines of the versions read; `kind` names the file in the message.
  CheckpointReader(std::string_view text, std::initializer_list<std::string_view> magics, std::string_view kind,
                   std::string where)
      : where_(std::move(where)) {
    std::istringstream in{std::string(text)};
    std::string l;
    std::getline(in, l);
    for (std::string_view m : magics)
      if (l == m) magic_ = l;
    if (magic_.empty()) fail("not a " + std::string(kind));
    bool ended = false;
    while (std::getline(in, l)) {
      if (l == "end") {
        ended = true;
        break;
      }
      const std::size_t sp = l.find(' ');
      if (sp == std::string::npos) fail("malformed line '" + l + "'");
      kv_[l.substr(0, sp)] = l.substr(sp + 1);
    }
    if (!ended) fail("truncated");
  }
  const std::string& magic() const noexcept { return magic_; }  // the version's first line
  bool has(const std::string& key) const { return kv_.count(key) != 0; }
  [[noreturn]] void fail(const std::string& why) const { throw std::runtime_error(where_ + ": corrupt checkpoint: " + why); }
  const std::string& text(const std::string& key) const {
    const auto it = kv_.find(key);
    if (it == kv_.end()) fail("missing '" + key + "'");
    return it->second;
  }
  std::vector<double> values(const std::string& key) const {
    std::vector<double> v;
    const char* p = text(key).c_str();
    while (*p) {
      char* end = nullptr;
      const double d = std::strtod(p, &end);
      if (end == p) fail("bad number in '" + key + "'");
      v.push_back(d);
      p = end;
      while (*p == ' ') ++p;
    }
    return v;
  }
  double scalar(const std::string& key) const {
    const std::vector<double> v = values(key);
    if (v.size() != 1) fail("'" + key + "' must hold one number");
    return v[0];
  }
  std::vector<double> array(const std::string& key) const {
    std::vector<double> v = values(key);
    if (v.empty() || static_cast<double>(v.size() - 1) != v[0]) fail("bad length of '" + key + "'");
    v.erase(v.begin());
    return v;
  }
  long integer(const std::string& key) const {
    const std::string& s = text(key);
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0') fail("bad integer in '" + key + "'");
    return v;
  }

 private:
  std::string where_, magic_;
  std::map<std::string, std::string> kv_;
};

}  // namespace wheelset::results
