// libFuzzer target: the frames-file loader, in two modes chosen by the first byte.
//
// - Raw text (first byte below 0xF0, so every plain TOML seed is one): the bytes are the file.
// - Structure (first byte 0xF0 or above): the bytes are a recipe that writes a TOML file — long
//   parent chains, many siblings, frames whose parents the bytes choose (forward references,
//   cycles, unknown parents), names with control bytes, NUL, quotes and dots, moving frames with
//   shuffled and repeated sample times, and nesting (dotted keys, table headers, arrays, inline
//   tables) from a few levels to far past the limit. Raw bytes rarely reach these shapes; the
//   recipe reaches them in a few steps, and the loader must stay linear on all of them.
//
// Invariants: a bad file is a FrameFileError (never a crash, another exception, or a message with
// a raw control character in it); a loaded graph lists each frame once, parents before children,
// each one level below its parent, and answers lookups with a unit rotation and a finite origin,
// or a typed quatframe::Error (separate trees, times outside the data, an origin that overflows).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <quatframe/frames_file.hpp>

namespace {

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_frames_file: %s: %s\n", what, detail.c_str());
  std::abort();
}

/// The recipe's bytes, read front to back; 0 once they run out (so every recipe ends).
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  [[nodiscard]] bool empty() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint32_t u16() { return static_cast<std::uint32_t>(byte()) << 8 | byte(); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

/// A TOML basic string holding `name` exactly (control bytes and NUL as \uXXXX).
std::string quoted(const std::string& name) {
  std::string out = "\"";
  for (const char ch : name) {
    const auto b = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (b < 0x20 || b == 0x7F) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", b);
      out += buffer;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

/// Writes a frames file from the recipe in `in`. Bounded: at most kMaxFrames frames, kMaxSamples
/// samples in all and kMaxNesting levels of each kind of nesting.
class Recipe {
 public:
  static constexpr std::size_t kMaxFrames = 5000, kMaxSamples = 5000, kMaxNesting = 100000;

  explicit Recipe(Bytes& in) : in_(in) {}

  std::string write() {
    for (int step = 0; step < 64 && !in_.empty(); ++step) {
      switch (in_.byte() % 8) {
        case 0:
          chain();
          break;
        case 1:
          siblings();
          break;
        case 2:
          chosen_parent();
          break;
        case 3:
          moving();
          break;
        case 4:
          nesting();
          break;
        case 5:
          rotation();
          break;
        case 6:
          text_ += "[frames." + quoted(odd_name()) + "]\n";
          break;  // a root, or a name again
        case 7:
          text_ += std::string(1, static_cast<char>(in_.byte()));
          break;  // a stray byte
      }
    }
    return text_;
  }

 private:
  /// A frame name: plain ("f12"), or from the bytes (control bytes, NUL, quotes, dots, '/').
  std::string name() {
    const std::uint8_t kind = in_.byte();
    if (kind < 0xC0 || names_.empty()) return "f" + std::to_string(names_.size());
    return odd_name();
  }
  std::string odd_name() {
    static const char kOdd[] = {'\0', '\x01', '\x1b', '\n', '\r', '\t', '\x7f', '"',
                                '\\', '.',    '/',    '[',  ']',  '#',  'a',    ' '};
    std::string out;
    const std::size_t n = in_.byte() % 8;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t b = in_.byte();
      out += b < 0x80 ? kOdd[b % sizeof kOdd] : static_cast<char>(b);  // the high half: C1 and broken UTF-8
    }
    return out;
  }
  /// An existing frame (or, rarely, a name that is not one: an unknown or a forward parent).
  std::string some_frame() {
    const std::uint32_t pick = in_.u16();
    if (names_.empty() || pick % 64 == 63) return "f" + std::to_string(pick % (names_.size() + 4));
    return names_[pick % names_.size()];
  }
  bool room(std::size_t more) const { return names_.size() + more <= kMaxFrames; }
  /// A count: mostly small (fast runs), up to `large` after a byte of 0xF0 or more (the shapes
  /// that were slow or crashed: thousands of levels, siblings or samples).
  std::size_t count(std::size_t large) {
    const std::uint8_t b = in_.byte();
    return b < 0xF0 ? b % 64u : std::min<std::size_t>(in_.u16() * (b - 0xEFu), large);
  }
  void frame(const std::string& name, const std::string* parent, const std::string& body = "") {
    text_ += "[frames." + quoted(name) + "]\n";
    if (parent != nullptr) text_ += "parent = " + quoted(*parent) + "\n";
    text_ += body;
    names_.push_back(name);
  }

  void chain() {  // a parent chain, up to kMaxFrames long
    const std::size_t n = 1 + count(kMaxFrames - 1);
    if (!room(n)) return;
    std::string parent = names_.empty() ? "" : some_frame();
    for (std::size_t i = 0; i < n; ++i) {
      const std::string child = "c" + std::to_string(names_.size());
      frame(child, parent.empty() ? nullptr : &parent);
      parent = child;
    }
  }
  void siblings() {  // many children of one frame
    const std::size_t n = 1 + count(kMaxFrames - 1);
    if (!room(n + 1)) return;
    if (names_.empty()) frame("root", nullptr);
    const std::string parent = some_frame();
    for (std::size_t i = 0; i < n; ++i) frame("s" + std::to_string(names_.size()), &parent);
  }
  void chosen_parent() {  // one frame, its parent chosen by the bytes (cycles need forward names)
    if (!room(1)) return;
    const std::string parent = some_frame();
    const std::string child = name();
    const bool root = in_.byte() % 8 == 0;
    frame(child, root ? nullptr : &parent);
  }
  void moving() {  // a moving frame, its sample times shuffled and sometimes repeated
    if (!room(1) || samples_ >= kMaxSamples) return;
    const std::size_t n = std::min(count(kMaxSamples), kMaxSamples - samples_);
    samples_ += n;
    const std::uint8_t spread = in_.byte();  // small: repeats likely; large: distinct
    std::vector<std::uint32_t> times(n);
    for (std::size_t i = 0; i < n; ++i) times[i] = static_cast<std::uint32_t>(i) * (spread % 4 == 0 ? 1 : spread);
    for (std::size_t i = n; i > 1; --i) std::swap(times[i - 1], times[in_.u16() % i]);  // Fisher–Yates
    if (n > 1 && spread % 3 == 0) {                                                     // a repeat
      const std::size_t to = in_.byte() % n;
      times[to] = times[in_.byte() % n];
    }
    std::string body = spread % 5 == 0 ? "" : "window = " + std::to_string(spread % 7 + 1) + "\n";
    const std::string me = "m" + std::to_string(names_.size());
    for (const std::uint32_t t : times) {
      body += "[[frames." + me +
              ".samples]]\ntime = " + (spread % 2 == 0 ? std::to_string(t) : std::to_string(t) + ".5") +
              "\naxis = [0, 0, 1]\nangle_deg = " + std::to_string(t % 360) + "\norigin_in_parent = [" +
              std::to_string(t) + ", 0, 0]\n";
    }
    const std::string parent = names_.empty() ? "" : some_frame();
    frame(me, parent.empty() ? nullptr : &parent, body);
  }
  void nesting() {  // one deeply nested line of one kind, around or far past the limit
    const std::uint8_t kind = in_.byte();
    const std::size_t depth = kind & 0x80 ? std::min<std::size_t>(in_.u16() * 2, kMaxNesting) : 100 + in_.byte() % 64;
    std::string line;
    switch (kind % 5) {
      case 0:  // a table header
        line = "[frames";
        for (std::size_t i = 0; i < depth; ++i) line += ".x";
        line += "]";
        break;
      case 1:  // a dotted key
        for (std::size_t i = 0; i < depth; ++i) line += "k.";
        line += "k = 1";
        break;
      case 2:  // arrays
        line = "a = " + std::string(depth, '[') + std::string(depth, ']');
        break;
      case 3:  // inline tables
        line = "t = ";
        for (std::size_t i = 0; i < depth; ++i) line += "{ t = ";
        line += "1" + std::string(depth, '}');
        break;
      case 4:  // the same inside strings and comments: no nesting at all
        line = "s = \"" + std::string(depth, '[') + "\" # " + std::string(depth, '{');
        break;
    }
    text_ += line + "\n";
  }
  void rotation() {  // a static frame with one rotation form and numbers from the bytes
    if (!room(1) || names_.empty()) return;
    // n numbers from the bytes, in order, joined by ", ".
    const auto numbers = [this](int n) {
      static const char* kNumbers[] = {"0",      "1",   "-1",  "0.5",    "1e308", "-1e308",
                                       "5e-324", "nan", "inf", "1e-300", "2",     "0.7071067811865476"};
      std::string out;
      for (int i = 0; i < n; ++i) {
        out += (i > 0 ? ", " : "") + std::string(kNumbers[in_.byte() % (sizeof kNumbers / sizeof *kNumbers)]);
      }
      return out;
    };
    std::string body;
    switch (in_.byte() % 4) {
      case 0:
        body = "quat = [" + numbers(4) + "]\n";
        break;
      case 1:
        body = "axis = [" + numbers(3) + "]\n";
        body += "angle_rad = " + numbers(1) + "\n";
        break;
      case 2:
        body = "euler = { seq = \"zyx\", kind = \"intrinsic\", angles_deg = [" + numbers(3) + "] }\n";
        break;
      case 3:
        body = "matrix = [[" + numbers(3);
        body += "], [" + numbers(3);
        body += "], [" + numbers(3) + "]]\n";
        break;
    }
    body += "origin_in_parent = [" + numbers(3) + "]\n";
    const std::string parent = some_frame();
    const std::string child = name();
    frame(child, &parent, body);
  }

  Bytes& in_;
  std::string text_;
  std::vector<std::string> names_;
  std::size_t samples_ = 0;
};

void check_message(const char* what) {
  for (const char* p = what; *p != '\0'; ++p) {
    const auto b = static_cast<unsigned char>(*p);
    if (b < 0x20 || b == 0x7F) broken("a raw control character in an error message", what);
  }
}

void check_graph(const quatframe::FrameGraph& graph) {
  const auto frames = graph.frames();
  std::unordered_map<std::string, int> depth_of;
  depth_of.reserve(frames.size());
  for (const auto& f : frames) {
    if (!depth_of.emplace(f.name, f.depth).second) broken("a frame listed twice", f.name);
    if (f.parent.empty() ? f.depth != 0 : depth_of.count(f.parent) == 0 || depth_of[f.parent] + 1 != f.depth) {
      broken("a frame listed before its parent, or at the wrong depth", f.name);
    }
  }
  // Every pair among the first few, the last two (the deep end of a chain) and the first moving
  // ones; a lookup walks the whole chain, so the probes are few when the graph is deep.
  std::vector<std::string> probe;
  const bool big = frames.size() > 1000;
  const std::size_t first = big ? 2 : 8;
  for (std::size_t i = 0; i < frames.size() && i < first; ++i) probe.push_back(frames[i].name);
  for (std::size_t i = frames.size() > first + 2 ? frames.size() - 2 : frames.size(); i < frames.size(); ++i) {
    probe.push_back(frames[i].name);
  }
  for (const auto& f : frames) {
    if (f.moving && probe.size() < first + (big ? 3 : 6)) probe.push_back(f.name);
  }
  for (const std::string& a : probe) {
    for (const std::string& b : probe) {
      for (const double t : {0.5, -1e300, 3.25}) {
        if (big && t != 0.5) continue;
        try {
          const auto x = graph.lookup(a, b, t, quatframe::Extrapolation::allow);
          if (!(std::abs(x.rotation.norm() - 1) < 1e-9)) broken("a rotation that is not unit", a + " <- " + b);
          if (!x.translation.allFinite()) broken("an origin that is not finite", a + " <- " + b);
        } catch (const quatframe::Error& e) {
          check_message(e.what());
          if (e.code() != quatframe::ErrorCode::disconnected && e.code() != quatframe::ErrorCode::out_of_range &&
              e.code() != quatframe::ErrorCode::non_finite) {
            broken("an unexpected error from a lookup", e.what());
          }
        }
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text;
  if (size > 0 && data[0] >= 0xF0) {
    Bytes in(data + 1, size - 1);
    text = Recipe(in).write();
  } else {
    text.assign(reinterpret_cast<const char*>(data), size);
  }
  quatframe::FrameGraph graph;
  try {
    graph = quatframe::parse_frames(text, "fuzz.toml");
  } catch (const quatframe::FrameFileError& e) {
    check_message(e.what());
    if (std::string(e.what()).rfind("fuzz.toml:", 0) != 0) broken("an error that does not name the file", e.what());
    return 0;
  } catch (const std::exception& e) {
    broken("not a FrameFileError", e.what());
  }
  check_graph(graph);
  return 0;
}
