// The BVH reader: a small lexer that knows lines and columns, an explicit stack for the
// HIERARCHY (no recursion: deep nesting in a hostile file cannot overflow the call stack), and a
// line-by-line MOTION reader.
#include <charconv>
#include <cmath>
#include <set>

#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::converters {
namespace {

// Concatenation without `"literal" + std::string` (GCC 12 warns falsely about it, -Wrestrict).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(std::string_view(parts)), ...);
  return s;
}

std::string quoted(std::string_view s) { return cat("'", s.substr(0, 40), s.size() > 40 ? "…'" : "'"); }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  [[noreturn]] void fail(int line, int col, const std::string& message) const { throw InputError(source_, line, col, message); }
  [[noreturn]] void failHere(const std::string& message) const { fail(token_line_, token_col_, message); }

  bool atEnd() {
    skip(true);
    return pos_ >= text_.size();
  }
  /// Next whitespace-delimited token, crossing line ends; empty at the end of the text.
  std::string_view word() {
    skip(true);
    return take();
  }
  /// Next token on the current line; empty when the line (or text) ends first.
  std::string_view wordOnLine() {
    skip(false);
    if (pos_ < text_.size() && isNewline(text_[pos_])) return {};
    return take();
  }
  /// The rest of the current line, trimmed (a joint name: may hold spaces and colons).
  std::string_view restOfLine() {
    skip(false);
    token_line_ = line_;
    token_col_ = col_;
    const size_t begin = pos_;
    while (pos_ < text_.size() && !isNewline(text_[pos_])) advance();
    size_t end = pos_;
    while (end > begin && isBlank(text_[end - 1])) --end;
    return text_.substr(begin, end - begin);
  }
  /// Moves past the end of the current line; false at the end of the text.
  bool nextLine() {
    while (pos_ < text_.size() && !isNewline(text_[pos_])) advance();
    if (pos_ >= text_.size()) return false;
    advance();
    return true;
  }
  /// Skips blank lines; true when a non-blank line follows (positioned at its first token).
  bool skipBlankLines() {
    while (true) {
      skip(false);
      if (pos_ >= text_.size()) return false;
      if (!isNewline(text_[pos_])) return true;
      advance();
    }
  }
  double number(const char* what) {
    const std::string_view t = word();
    return toNumber(t, what);
  }
  double toNumber(std::string_view t, const char* what) const {
    if (t.empty()) failHere(cat("unexpected end of file, expected ", what));
    const std::string_view n = t.size() > 1 && t[0] == '+' ? t.substr(1) : t;
    double v = 0;
    const auto [ptr, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
    if (ec == std::errc::result_out_of_range) failHere(cat("number out of range: ", quoted(t)));
    if (ec != std::errc() || ptr != n.data() + n.size()) failHere(cat("expected ", what, ", found ", quoted(t)));
    if (!std::isfinite(v)) failHere(cat("non-finite value ", quoted(t), " (NaN and Inf are not allowed)"));
    return v;
  }
  int line() const { return token_line_; }
  int column() const { return token_col_; }
  int currentLine() const { return line_; }

 private:
  static bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
  static bool isNewline(char c) { return c == '\n' || c == '\r'; }
  void advance() {
    const char c = text_[pos_++];
    if (c == '\n' || (c == '\r' && (pos_ >= text_.size() || text_[pos_] != '\n'))) {
      ++line_;
      col_ = 1;
    } else if (c != '\r') {
      ++col_;
    }
  }
  void skip(bool newlines) {
    while (pos_ < text_.size() && (isBlank(text_[pos_]) || (newlines && isNewline(text_[pos_])))) advance();
  }
  std::string_view take() {
    token_line_ = line_;
    token_col_ = col_;
    const size_t begin = pos_;
    while (pos_ < text_.size() && !isBlank(text_[pos_]) && !isNewline(text_[pos_])) advance();
    return text_.substr(begin, pos_ - begin);
  }

  std::string_view text_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  int token_line_ = 1, token_col_ = 1;
};

bool parseChannel(std::string_view name, BvhChannel& out) {
  static constexpr std::string_view kNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i)
    if (iequals(name, kNames[i])) {
      out = static_cast<BvhChannel>(i);
      return true;
    }
  return false;
}

// One open block of the HIERARCHY: a joint, or an End Site of the joint `joint`.
struct Open {
  int joint;
  bool end_site;
  int line;
  bool has_offset = false, has_channels = false;
};

BvhSkeleton parseHierarchy(Lexer& lx) {
  BvhSkeleton sk;
  std::vector<Open> stack;
  std::set<std::string, std::less<>> names;
  const std::string_view first = lx.word();
  if (first.empty()) lx.failHere("empty file (expected HIERARCHY)");
  if (!iequals(first, "HIERARCHY")) lx.failHere(cat("expected HIERARCHY, found ", quoted(first)));
  auto openBrace = [&](bool already) {
    if (already) return;
    const std::string_view b = lx.word();
    if (b != "{") lx.failHere(b.empty() ? std::string("unexpected end of file, expected '{'") : cat("expected '{', found ", quoted(b)));
  };
  while (true) {
    const std::string_view t = lx.word();
    const int line = lx.line(), col = lx.column();
    if (t.empty()) {
      if (stack.empty()) lx.fail(line, col, "unexpected end of file: no MOTION section");
      const Open& o = stack.back();
      lx.fail(line, col, cat("unexpected end of file inside ", o.end_site ? "an End Site of " : "joint ", sk.joints[o.joint].name,
                             " (opened at line ", std::to_string(o.line), "): the file is truncated"));
    }
    if (stack.empty()) {
      if (iequals(t, "MOTION")) {
        if (sk.joints.empty()) lx.fail(line, col, "MOTION before any ROOT: the HIERARCHY is empty");
        return sk;
      }
      if (!iequals(t, "ROOT")) lx.fail(line, col, cat("expected ROOT or MOTION, found ", quoted(t)));
    }
    if (iequals(t, "ROOT") || iequals(t, "JOINT")) {
      const bool root = iequals(t, "ROOT");
      if (!stack.empty() && (root || stack.back().end_site))
        lx.fail(line, col, root ? "ROOT inside another joint" : "JOINT inside an End Site");
      std::string_view name = lx.restOfLine();
      bool brace = false;
      if (!name.empty() && name.back() == '{') {
        name.remove_suffix(1);
        while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
        brace = true;
      }
      if (name.empty()) lx.fail(line, col, cat(t, " without a name"));
      if (!names.insert(std::string(name)).second) lx.fail(line, col, cat("joint name ", quoted(name), " used twice"));
      BvhJoint j;
      j.name = std::string(name);
      j.parent = stack.empty() ? -1 : stack.back().joint;
      j.line = line;
      sk.joints.push_back(std::move(j));
      openBrace(brace);
      stack.push_back({sk.jointCount() - 1, false, line});
    } else if (iequals(t, "End")) {
      const std::string_view site = lx.wordOnLine();
      if (!iequals(site, "Site")) lx.fail(line, col, cat("expected 'End Site', found ", quoted(t), " ", quoted(site)));
      if (stack.back().end_site) lx.fail(line, col, "End Site inside an End Site");
      const std::string_view rest = lx.restOfLine();
      if (!rest.empty() && rest != "{") lx.failHere(cat("unexpected ", quoted(rest), " after End Site"));
      openBrace(rest == "{");
      sk.joints[stack.back().joint].end_sites.push_back(Eigen::Vector3d::Zero());
      stack.push_back({stack.back().joint, true, line});
    } else if (iequals(t, "OFFSET")) {
      Open& o = stack.back();
      if (o.has_offset) lx.fail(line, col, "second OFFSET in one block");
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) v[k] = lx.number("an OFFSET coordinate");
      (o.end_site ? sk.joints[o.joint].end_sites.back() : sk.joints[o.joint].offset) = v;
      o.has_offset = true;
    } else if (iequals(t, "CHANNELS")) {
      Open& o = stack.back();
      if (o.end_site) lx.fail(line, col, "CHANNELS inside an End Site");
      if (o.has_channels) lx.fail(line, col, "second CHANNELS in one joint");
      const double n = lx.number("the channel count");
      if (n < 0 || n > 6 || n != std::floor(n))
        lx.failHere(cat("channel count must be a whole number 0…6, found ", formatNumber(n)));
      BvhJoint& j = sk.joints[o.joint];
      j.first_channel = sk.channel_count;
      for (int k = 0; k < static_cast<int>(n); ++k) {
        const std::string_view c = lx.wordOnLine();
        BvhChannel ch{};
        if (c.empty())
          lx.fail(lx.currentLine(), 0, cat("CHANNELS ", formatNumber(n), " of joint ", j.name, " lists only ", std::to_string(k), " channel names"));
        if (!parseChannel(c, ch)) lx.failHere(cat("unknown channel ", quoted(c), " (expected Xposition … Zrotation)"));
        for (BvhChannel e : j.channels)
          if (e == ch) lx.failHere(cat("channel ", quoted(c), " listed twice for joint ", j.name));
        j.channels.push_back(ch);
      }
      const std::string_view extra = lx.wordOnLine();
      if (!extra.empty())
        lx.failHere(cat("CHANNELS ", formatNumber(n), " of joint ", j.name, " is followed by a further name ", quoted(extra)));
      sk.channel_count += static_cast<int>(n);
      o.has_channels = true;
    } else if (t == "}") {
      if (stack.back().end_site && !stack.back().has_offset) lx.fail(line, col, "End Site without OFFSET");
      stack.pop_back();
    } else if (t == "{") {
      lx.fail(line, col, "unexpected '{'");
    } else {
      lx.fail(line, col, cat("unknown keyword ", quoted(t), " in HIERARCHY"));
    }
  }
}

void parseMotion(Lexer& lx, BvhMotion& m) {
  // "Frames: N"
  std::string_view t = lx.word();
  std::string_view count_text;
  if (iequals(t, "Frames:")) {
    count_text = lx.word();
  } else if (t.size() > 7 && iequals(t.substr(0, 7), "Frames:")) {
    count_text = t.substr(7);
  } else {
    lx.failHere(t.empty() ? std::string("unexpected end of file, expected 'Frames:'") : cat("expected 'Frames:', found ", quoted(t)));
  }
  const double frames = lx.toNumber(count_text, "the frame count");
  if (frames < 0 || frames != std::floor(frames) || frames > 1e8) lx.failHere(cat("frame count must be a whole number ≥ 0, found ", quoted(count_text)));
  // "Frame Time: t"
  t = lx.word();
  if (!iequals(t, "Frame")) lx.failHere(t.empty() ? std::string("unexpected end of file, expected 'Frame Time:'") : cat("expected 'Frame Time:', found ", quoted(t)));
  t = lx.word();
  std::string_view time_text;
  if (iequals(t, "Time:")) {
    time_text = lx.word();
  } else if (t.size() > 5 && iequals(t.substr(0, 5), "Time:")) {
    time_text = t.substr(5);
  } else {
    lx.failHere(cat("expected 'Time:', found ", quoted(t)));
  }
  m.frame_time_s = lx.toNumber(time_text, "the frame time in seconds");
  if (!(m.frame_time_s > 0)) lx.failHere(cat("frame time must be positive, found ", quoted(time_text)));
  lx.nextLine();
  const int n = static_cast<int>(frames), width = m.skeleton.channel_count;
  m.values.resize(n, width);
  for (int f = 0; f < n; ++f) {
    if (!lx.skipBlankLines())
      lx.fail(lx.currentLine(), 0, cat("the file is truncated: 'Frames: ", std::to_string(n), "' declared, ", std::to_string(f), " motion lines found"));
    const int line = lx.currentLine();
    double* row = m.values.row(f).data();
    int k = 0;
    for (std::string_view v = lx.wordOnLine(); !v.empty(); v = lx.wordOnLine()) {
      if (k == width)
        lx.fail(line, 0, cat("motion line of frame ", std::to_string(f), " has more than the ", std::to_string(width), " values the HIERARCHY declares"));
      row[k++] = lx.toNumber(v, "a channel value");
    }
    if (k != width)
      lx.fail(line, 0, cat("motion line of frame ", std::to_string(f), " has ", std::to_string(k), " values, the HIERARCHY declares ", std::to_string(width), " channels"));
    lx.nextLine();
  }
  if (!lx.atEnd()) {
    lx.skipBlankLines();
    const int line = lx.currentLine();
    lx.fail(line, 0, cat("more motion lines than 'Frames: ", std::to_string(n), "' declares"));
  }
}

}  // namespace

const char* bvhChannelName(BvhChannel c) {
  static const char* kNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return kNames[static_cast<int>(c)];
}

int BvhSkeleton::endSiteCount() const {
  int n = 0;
  for (const BvhJoint& j : joints) n += static_cast<int>(j.end_sites.size());
  return n;
}

int BvhSkeleton::find(std::string_view name) const {
  for (int i = 0; i < jointCount(); ++i)
    if (joints[i].name == name) return i;
  return -1;
}

int BvhSkeleton::at(std::string_view name, const std::string& source) const {
  const int i = find(name);
  if (i < 0) throw InputError(source, 0, 0, cat("the BVH skeleton has no joint ", quoted(name)));
  return i;
}

BvhMotion parseBvh(std::string_view text, const std::string& source) {
  Lexer lx(text, source);
  BvhMotion m;
  m.skeleton = parseHierarchy(lx);
  parseMotion(lx, m);
  return m;
}

BvhMotion readBvh(const std::filesystem::path& path) { return parseBvh(readWholeFile(path), path.string()); }

BvhUnit parseBvhUnit(std::string_view name) {
  if (name == "auto") return BvhUnit::Auto;
  if (name == "mm") return BvhUnit::Millimetre;
  if (name == "cm") return BvhUnit::Centimetre;
  if (name == "m") return BvhUnit::Metre;
  if (name == "inch" || name == "in") return BvhUnit::Inch;
  if (name == "cmu") return BvhUnit::CmuAsf;
  if (name == "unknown") return BvhUnit::Unknown;
  throw UsageError(cat("unknown BVH length unit ", quoted(name), " (known: auto, mm, cm, m, inch, cmu, unknown)"));
}

const char* bvhUnitName(BvhUnit unit) {
  switch (unit) {
    case BvhUnit::Auto: return "auto";
    case BvhUnit::Millimetre: return "mm";
    case BvhUnit::Centimetre: return "cm";
    case BvhUnit::Metre: return "m";
    case BvhUnit::Inch: return "inch";
    case BvhUnit::CmuAsf: return "cmu";
    case BvhUnit::Unknown: return "unknown";
  }
  return "?";
}

double bvhUnitToMm(BvhUnit unit) {
  switch (unit) {
    case BvhUnit::Millimetre: return 1.0;
    case BvhUnit::Centimetre: return 10.0;
    case BvhUnit::Metre: return 1000.0;
    case BvhUnit::Inch: return 25.4;
    case BvhUnit::CmuAsf: return 25.4 / 0.45;
    default: return 0.0;
  }
}

}  // namespace mmmsim::converters
