// quatframe frames: the frames file (TOML) loader — the one place the library reads a file.
// Needs toml++ (Debian libtomlplusplus-dev); link quatframe::frames_file.
//
//   [frames.A]                      # no parent: a root
//   [frames.B]
//   parent = "A"
//   axis = [0, 0, 1]                # B = A turned 90° about A's z (axis in the parent)
//   angle_deg = 90
//   origin_in_parent = [1, 0, 0]    # optional: B's origin written in A
//
// Each frame gives at most one rotation (none: the identity): `axis` with `angle_deg` or
// `angle_rad`; `quat = [w, x, y, z]` (^parent_frame q, scalar first, frame rotation);
// `matrix = [[..], [..], [..]]` (^parent_frame M, rows); `euler = { seq = "zyx", kind =
// "intrinsic" | "extrinsic", angles_deg | angles_rad = [a1, a2, a3] }`. A moving frame has
// `window` (seconds kept) and `[[frames.X.samples]]`, each with `time` and the same keys.
// Unknown keys are errors, so a misspelt key is never silently ignored.
//
// A top-level `convention = "frame" | "ros" | "scipy" | "eigen" | "jpl"` says how `quat` and
// `matrix` are written in the whole file: "frame" (the default) as above; "ros" and "scipy"
// `quat = [x, y, z, w]`, active (what tf2_echo and scipy's as_quat print for the frame relative
// to its parent), and `matrix` the active one, (^parent_frame M)ᵀ; "eigen" active `[w, x, y, z]`
// and the active matrix; "jpl" JPL `[x, y, z, w]` of ^parent_frame and the matrix ^parent_frame M.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "frame_graph.hpp"

namespace quatframe {

/// A bad frames file: `what()` is "FILE:LINE: KEY: problem". Its code() is the library's code
/// for the problem (bad_file for syntax and keys, cycle, duplicate_frame, not_unit, …).
class FrameFileError : public Error {
 public:
  FrameFileError(ErrorCode code, const std::string& file, std::size_t line, const std::string& key,
                 const std::string& problem)
      : Error(code, file + ":" + std::to_string(line) + ": " + (key.empty() ? "" : key + ": ") + problem),
        file_(file),
        line_(line),
        key_(key) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string key_;
};

/// How deeply a frames file may nest, checked on the raw text before toml++ (which recurses on
/// nesting) sees it: the parts of a table header (`[frames.B]`: 2) plus, at any point of a line,
/// the parts of its dotted key and the arrays and inline tables open around it. A frames file
/// needs at most 9 (`samples = [{ euler = { angles_deg = [..] } }]` in `[frames.X]`); deeper is
/// refused with FrameFileError (bad_file) naming the line. Strings and comments are not counted.
inline constexpr int frames_file_max_nesting = 128;

namespace detail {

/// Throws FrameFileError(bad_file) at the first line of `text` that nests deeper than `limit`
/// (see frames_file_max_nesting). One pass, no recursion, O(size) time and O(limit) memory. A
/// model of TOML's structure only: what it cannot follow is left to toml++ to report.
inline void check_frames_file_nesting(std::string_view text, const std::string& file,
                                      int limit = frames_file_max_nesting) {
  enum class Mode { line_start, header, after_header, key, value };
  struct Open {
    char kind;  // '[' array or '{' inline table
    int inner;  // the depth of what is directly inside it
    int outer;  // the depth before it opened
  };
  std::vector<Open> open;
  std::size_t line = 1;
  Mode mode = Mode::line_start;
  int table_depth = 0;  // the parts of the last table header
  int depth = 0;        // the depth at the cursor
  int parts = 0;        // the parts of the key (or header) being read
  bool in_part = false;
  const auto refuse = [&] {
    throw FrameFileError(ErrorCode::bad_file, file, line, "",
                         "nested deeper than " + std::to_string(limit) +
                             " levels (table header parts, dotted key parts, arrays and inline tables together; a "
                             "frames file needs at most 9): refused before parsing");
  };
  const auto deeper = [&](int d) {
    if (d > limit) refuse();
  };
  const std::size_t n = text.size();
  // Skips the string starting at i (a quote), counting its newlines; returns the index after it.
  const auto skip_string = [&](std::size_t i) {
    const char q = text[i];
    const bool basic = q == '"';
    if (i + 2 < n && text[i + 1] == q && text[i + 2] == q) {  // multi-line: up to the closing triple
      std::size_t j = i + 3;
      while (j < n) {
        if (basic && text[j] == '\\') {
          if (j + 1 < n && text[j + 1] == '\n') ++line;
          j += 2;
          continue;
        }
        if (text[j] == '\n') ++line;
        if (text[j] == q && j + 2 < n && text[j + 1] == q && text[j + 2] == q) {
          j += 3;
          for (int extra = 0; extra < 2 && j < n && text[j] == q; ++extra) ++j;  // """a"""" ends in a quote
          return j;
        }
        ++j;
      }
      return n;
    }
    std::size_t j = i + 1;
    while (j < n && text[j] != q && text[j] != '\n')
      j += basic && text[j] == '\\' && j + 1 < n && text[j + 1] != '\n' ? 2 : 1;
    return j < n && text[j] == q ? j + 1 : j;
  };
  const auto start_key = [&] {
    mode = Mode::key;
    parts = 1;
    in_part = false;
  };
  for (std::size_t i = 0; i < n;) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      if (open.empty() || mode == Mode::header || mode == Mode::after_header) {
        mode = Mode::line_start;
        open.clear();
      }
      continue;
    }
    if (c == '#') {  // a comment, up to the newline
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    switch (mode) {
      case Mode::line_start:
        if (c == '[') {
          mode = Mode::header;
          parts = 1;
          ++i;
          if (i < n && text[i] == '[') ++i;
          continue;
        }
        depth = table_depth;
        start_key();
        continue;  // the same character, as part of the key
      case Mode::header:
        if (c == '.') {
          deeper(++parts);
        } else if (c == ']') {
          table_depth = parts;
          mode = Mode::after_header;
        } else if (c == '"' || c == '\'') {
          i = skip_string(i);
          continue;
        }
        ++i;
        continue;
      case Mode::after_header:
        ++i;
        continue;
      case Mode::key:
        if (c == '"' || c == '\'') {
          deeper(depth + parts);
          i = skip_string(i);
          continue;
        }
        if (c == '.') {
          ++parts;
        } else if (c == '=') {
          depth += parts;
          deeper(depth);
          mode = Mode::value;
        } else if (c == '}' && !open.empty()) {  // {} or a trailing comma
          depth = open.back().outer;
          open.pop_back();
          mode = Mode::value;
        } else {
          deeper(depth + parts);
        }
        ++i;
        continue;
      case Mode::value:
        if (c == '"' || c == '\'') {
          i = skip_string(i);
          continue;
        }
        if (c == '[' || c == '{') {
          open.push_back({c, depth + 1, depth});
          deeper(++depth);
          if (c == '{') start_key();
        } else if ((c == ']' || c == '}') && !open.empty()) {
          depth = open.back().outer;
          open.pop_back();
        } else if (c == ',' && !open.empty()) {
          depth = open.back().inner;
          if (open.back().kind == '{') start_key();
        }
        ++i;
        continue;
    }
  }
}

template <typename T>
class FramesFileReader {
 public:
  explicit FramesFileReader(std::string file) : file_(std::move(file)) {}

  BasicFrameGraph<T> read(std::string_view text) {
    check_frames_file_nesting(text, file_);  // toml++ recurses on nesting: bounded first
    toml::table root;
    try {
      root = toml::parse(text, file_);
    } catch (const toml::parse_error& e) {
      throw FrameFileError(ErrorCode::bad_file, file_, e.source().begin.line, "", std::string(e.description()));
    }
    for (const auto& [key, node] : root) {
      if (key.str() == "convention") {
        const std::optional<std::string> c = node.template value<std::string>();
        if (!c || (*c != "frame" && *c != "ros" && *c != "scipy" && *c != "eigen" && *c != "jpl")) {
          fail(node, "convention", "must be one of \"frame\", \"ros\", \"scipy\", \"eigen\", \"jpl\"");
        }
        scalar_last_ = *c == "ros" || *c == "scipy" || *c == "jpl";
        active_quat_ = *c != "frame";  // JPL's x y z w are the active quaternion's numbers
        active_matrix_ = *c == "ros" || *c == "scipy" || *c == "eigen";
        continue;
      }
      if (key.str() != "frames")
        fail(node, std::string(key.str()), "unknown key (the file holds [frames.NAME] tables and a convention)");
    }
    const toml::table* frames = root["frames"].as_table();
    if (frames == nullptr) {
      throw FrameFileError(ErrorCode::bad_file, file_, 1, "frames", "no [frames.NAME] tables in the file");
    }
    Definitions defs;
    std::vector<std::string> names;
    for (const auto& [key, node] : *frames) {
      const std::string name(key.str());
      const toml::table* t = node.as_table();
      if (t == nullptr) fail(node, "frames." + name, "must be a table ([frames." + name + "])");
      defs.emplace(name, t);
      names.push_back(name);
    }
    // Parents before children, by a loop (no recursion: a chain may be as long as the file): from
    // each frame not yet added, walk up to an added frame or a root, then add the walk top down.
    // A parent met again on the same walk is a cycle. O(n) for n frames, at any depth.
    BasicFrameGraph<T> graph;
    constexpr std::size_t kAdded = static_cast<std::size_t>(-1);
    std::unordered_map<std::string, std::size_t> seen;  // kAdded, or the index on the current walk
    seen.reserve(names.size());
    std::vector<std::string> walk;
    for (const std::string& name : names) {
      if (seen.count(name) != 0) continue;
      walk.clear();
      std::string cur = name;
      for (;;) {
        seen[cur] = walk.size();
        walk.push_back(cur);
        const std::optional<std::string> parent = parent_of(cur, *defs.at(cur), defs);
        if (!parent) break;
        const auto it = seen.find(*parent);
        if (it != seen.end() && it->second == kAdded) break;
        if (it != seen.end()) cycle(walk, it->second, *defs.at(*parent));
        cur = *parent;
      }
      for (std::size_t i = walk.size(); i-- > 0;) {
        add_frame(walk[i], *defs.at(walk[i]), graph);
        seen[walk[i]] = kAdded;
      }
    }
    return graph;
  }

 private:
  bool scalar_last_ = false, active_quat_ = false, active_matrix_ = false;  // the file's convention

  [[noreturn]] void fail(const toml::node& node, const std::string& key, const std::string& problem,
                         ErrorCode code = ErrorCode::bad_file) const {
    throw FrameFileError(code, file_, node.source().begin.line, key, problem);
  }

  using Definitions = std::unordered_map<std::string, const toml::table*>;

  /// The parent a frame's table names, checked: a string naming a frame of the file.
  std::optional<std::string> parent_of(const std::string& name, const toml::table& t, const Definitions& defs) const {
    const toml::node* p = t.get("parent");
    if (p == nullptr) return std::nullopt;
    const std::string key = "frames." + name + ".parent";
    if (!p->is_string()) fail(*p, key, "must be a string (the parent frame's name)");
    std::string parent = *p->value<std::string>();
    if (defs.count(parent) == 0) fail(*p, key, "unknown frame '" + parent + "'", ErrorCode::unknown_frame);
    return parent;
  }

  /// The cycle walk[from] -> … -> walk.back() -> walk[from], at the table of walk[from]; a long
  /// one names its first and last frames and its length.
  [[noreturn]] void cycle(const std::vector<std::string>& walk, std::size_t from, const toml::table& at) const {
    const std::size_t count = walk.size() - from;
    std::string loop;
    for (std::size_t i = from; i < walk.size(); ++i) {
      if (count > 8 && i == from + 3) {
        loop += "… -> ";
        i = walk.size() - 4;
        continue;
      }
      loop += walk[i] + " -> ";
    }
    loop += walk[from];
    if (count > 8) loop += " (" + std::to_string(count) + " frames)";
    fail(at, "frames." + walk[from] + ".parent", "cycle: " + loop, ErrorCode::cycle);
  }

  /// A sample read from the file, before the samples are sorted by time.
  struct PendingSample {
    T time;
    RigidTransform<T> pose;
    std::size_t index;            // in the file: samples[index]
    const toml::node* time_node;  // for its line
  };

  /// Adds one frame whose parent (if any) is in the graph already.
  void add_frame(const std::string& name, const toml::table& t, BasicFrameGraph<T>& graph) const {
    const std::string key = "frames." + name;
    const toml::node* p = t.get("parent");
    const std::optional<std::string> parent = p != nullptr ? p->value<std::string>() : std::nullopt;
    try {
      if (!parent) {
        check_keys(t, key, {"parent"});
        graph.add_root(name);
      } else if (t.contains("samples") || t.contains("window")) {
        check_keys(t, key, {"parent", "window", "samples"});
        const toml::node* w = t.get("window");
        const T window = w == nullptr ? T(0) : number(*w, key + ".window");
        if (w != nullptr && !(window > T(0))) fail(*w, key + ".window", "must be a positive number of seconds");
        graph.add_moving_frame(name, *parent, window);
        const toml::array* samples = t.get("samples") != nullptr ? t.get("samples")->as_array() : nullptr;
        if (samples == nullptr || samples->empty()) {
          fail(t, key + ".samples", "a moving frame needs [[" + key + ".samples]] tables");
        }
        // Read them all, sort once by time (stable: equal times keep the file's order, so that
        // the error names the two in the order written), refuse a repeated time, and add them in
        // increasing order, each O(1): O(n log n) for n samples in any order.
        std::vector<PendingSample> pending;
        pending.reserve(samples->size());
        for (std::size_t i = 0; i < samples->size(); ++i) {
          const std::string skey = key + ".samples[" + std::to_string(i) + "]";
          const toml::table* st = (*samples)[i].as_table();
          if (st == nullptr) fail((*samples)[i], skey, "must be a table");
          check_keys(*st, skey, {"time"}, true);
          const toml::node* time = st->get("time");
          if (time == nullptr) fail(*st, skey + ".time", "missing");
          const T at = number(*time, skey + ".time");
          pending.push_back({at, read_pose(*st, skey), i, time});
        }
        std::stable_sort(pending.begin(), pending.end(),
                         [](const PendingSample& a, const PendingSample& b) { return a.time < b.time; });
        for (std::size_t k = 1; k < pending.size(); ++k) {
          const PendingSample& first = pending[k - 1];
          const PendingSample& again = pending[k];
          if (again.time == first.time) {
            fail(*again.time_node, key + ".samples[" + std::to_string(again.index) + "].time",
                 "time " + ::quatframe::detail::str(again.time) + " is given twice, on lines " +
                     std::to_string(first.time_node->source().begin.line) + " and " +
                     std::to_string(again.time_node->source().begin.line) + " (samples[" + std::to_string(first.index) +
                     "] and samples[" + std::to_string(again.index) + "]): each sample needs its own time",
                 ErrorCode::not_increasing);
          }
        }
        for (const PendingSample& sample : pending) {
          try {
            graph.add_sample(name, sample.time, sample.pose);
          } catch (const Error& e) {
            fail(*sample.time_node, key + ".samples[" + std::to_string(sample.index) + "]", e.what(), e.code());
          }
        }
      } else {
        check_keys(t, key, {"parent"}, true);
        graph.add_frame(name, *parent, read_pose(t, key));
      }
    } catch (const FrameFileError&) {
      throw;
    } catch (const Error& e) {
      fail(t, key, e.what(), e.code());
    }
  }

  /// Rejects keys other than `allowed` (and the pose keys when `pose`).
  void check_keys(const toml::table& t, const std::string& key, std::set<std::string> allowed,
                  bool pose = false) const {
    if (pose) {
      for (const char* k : {"axis", "angle_deg", "angle_rad", "quat", "matrix", "euler", "origin_in_parent"}) {
        allowed.insert(k);
      }
    }
    for (const auto& [k, node] : t) {
      if (allowed.count(std::string(k.str())) == 0) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(node, key + "." + std::string(k.str()), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  /// A number, as T. Integers are taken exactly; floats as toml++ parsed them (to double).
  [[nodiscard]] T number(const toml::node& node, const std::string& key) const {
    if (const auto i = node.as_integer()) return T(i->get());
    const std::optional<double> v = node.value<double>();
    if (!v || !node.is_number()) fail(node, key, "must be a number");
    if (!std::isfinite(*v)) fail(node, key, "must be finite", ErrorCode::non_finite);
    return T(*v);
  }

  [[nodiscard]] std::vector<T> numbers(const toml::node& node, const std::string& key, std::size_t count) const {
    const toml::array* a = node.as_array();
    if (a == nullptr) fail(node, key, "must be an array of " + std::to_string(count) + " numbers");
    if (a->size() != count) {
      fail(node, key, "must have " + std::to_string(count) + " numbers, has " + std::to_string(a->size()));
    }
    std::vector<T> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(number((*a)[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  /// The pose (parent_from_frame) described by a frame's or a sample's keys.
  [[nodiscard]] RigidTransform<T> read_pose(const toml::table& t, const std::string& key) const {
    const T pi = T(EIGEN_PI);
    int forms = 0;
    Quaternion<T> q_parent_frame;  // ^parent_frame q
    const toml::node* where = &t;
    std::string what = key;
    try {
      if (const toml::node* axis = t.get("axis")) {
        ++forms;
        where = axis;
        what = key + ".axis";
        const std::vector<T> a = numbers(*axis, what, 3);
        const toml::node* deg = t.get("angle_deg");
        const toml::node* rad = t.get("angle_rad");
        if ((deg == nullptr) == (rad == nullptr)) fail(*axis, key, "axis needs exactly one of angle_deg or angle_rad");
        const T angle =
            deg != nullptr ? number(*deg, key + ".angle_deg") * (pi / T(180)) : number(*rad, key + ".angle_rad");
        q_parent_frame = quaternion_from_axis_angle(Vector3<T>(a[0], a[1], a[2]), angle);
      } else if (t.contains("angle_deg") || t.contains("angle_rad")) {
        const toml::node* n = t.get("angle_deg") != nullptr ? t.get("angle_deg") : t.get("angle_rad");
        fail(*n, key, "an angle needs an axis");
      }
      if (const toml::node* quat = t.get("quat")) {
        ++forms;
        where = quat;
        what = key + ".quat";
        const std::vector<T> c = numbers(*quat, what, 4);
        const Quaternion<T> q =
            scalar_last_ ? Quaternion<T>(c[3], c[0], c[1], c[2]) : Quaternion<T>(c[0], c[1], c[2], c[3]);
        check_unit_quaternion(q);
        q_parent_frame = active_quat_ ? q.normalized().conjugate() : q.normalized();
      }
      if (const toml::node* matrix = t.get("matrix")) {
        ++forms;
        where = matrix;
        what = key + ".matrix";
        const toml::array* rows = matrix->as_array();
        if (rows == nullptr || rows->size() != 3) fail(*matrix, what, "must be 3 rows of 3 numbers");
        Matrix3<T> m;
        for (std::size_t r = 0; r < 3; ++r) {
          const std::vector<T> row = numbers((*rows)[r], what + "[" + std::to_string(r) + "]", 3);
          for (std::size_t c = 0; c < 3; ++c) m(static_cast<int>(r), static_cast<int>(c)) = row[c];
        }
        q_parent_frame = quaternion_from_matrix(active_matrix_ ? Matrix3<T>(m.transpose()) : m);
      }
      if (const toml::node* euler = t.get("euler")) {
        ++forms;
        where = euler;
        what = key + ".euler";
        q_parent_frame = read_euler(*euler, what, pi);
      }
    } catch (const FrameFileError&) {
      throw;
    } catch (const Error& e) {
      fail(*where, what, e.what(), e.code());
    }
    if (forms > 1) fail(t, key, "give one rotation (axis/angle, quat, matrix or euler), not " + std::to_string(forms));
    Vector3<T> origin = Vector3<T>::Zero();
    if (const toml::node* o = t.get("origin_in_parent")) {
      const std::vector<T> v = numbers(*o, key + ".origin_in_parent", 3);
      origin = Vector3<T>(v[0], v[1], v[2]);
    }
    // The pose of the frame in its parent: rotation ^frame_parent q = (^parent_frame q)*.
    return {q_parent_frame.conjugate(), origin};
  }

  [[nodiscard]] Quaternion<T> read_euler(const toml::node& node, const std::string& key, const T& pi) const {
    const toml::table* e = node.as_table();
    if (e == nullptr) fail(node, key, "must be a table { seq = \"zyx\", kind = \"intrinsic\", angles_deg = [..] }");
    check_keys(*e, key, {"seq", "kind", "angles_deg", "angles_rad"});
    const toml::node* seq = e->get("seq");
    const toml::node* kind = e->get("kind");
    if (seq == nullptr || !seq->is_string()) fail(node, key + ".seq", "missing: one of the 12 sequences, e.g. \"zyx\"");
    if (kind == nullptr || !kind->is_string()) fail(node, key + ".kind", "missing: \"intrinsic\" or \"extrinsic\"");
    const std::string k = kind->value<std::string>().value_or("");
    if (k != "intrinsic" && k != "extrinsic")
      fail(*kind, key + ".kind", "must be \"intrinsic\" or \"extrinsic\", not \"" + k + "\"");
    EulerSequence sequence = EulerSequence::zyx();
    try {
      sequence = EulerSequence::parse(seq->value<std::string>().value_or(""));
    } catch (const Error& err) {
      fail(*seq, key + ".seq", err.what(), err.code());
    }
    const toml::node* deg = e->get("angles_deg");
    const toml::node* rad = e->get("angles_rad");
    if ((deg == nullptr) == (rad == nullptr)) fail(node, key, "needs exactly one of angles_deg or angles_rad");
    const std::vector<T> a =
        numbers(deg != nullptr ? *deg : *rad, key + (deg != nullptr ? ".angles_deg" : ".angles_rad"), 3);
    const T scale = deg != nullptr ? pi / T(180) : T(1);
    return quaternion_from_euler(Vector3<T>(a[0] * scale, a[1] * scale, a[2] * scale), sequence,
                                 k == "intrinsic" ? EulerFrame::intrinsic : EulerFrame::extrinsic);
  }

  std::string file_;
};

}  // namespace detail

/// Parses frames-file text into a graph of scalar T (double unless asked); `file_name` appears
/// in error messages. Throws FrameFileError.
template <typename T = double>
[[nodiscard]] BasicFrameGraph<T> parse_frames(std::string_view text, const std::string& file_name = "<frames>") {
  return detail::FramesFileReader<T>(file_name).read(text);
}

/// Reads and parses a frames file. Throws FrameFileError (unreadable file: line 0).
template <typename T = double>
[[nodiscard]] BasicFrameGraph<T> load_frames_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw FrameFileError(ErrorCode::bad_file, path, 0, "", "cannot open the file");
  std::string text;
  char buffer[1 << 14];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
    text.append(buffer, n);
    if (text.size() > (std::size_t(64) << 20)) {
      std::fclose(f);
      throw FrameFileError(ErrorCode::bad_file, path, 0, "", "file larger than 64 MiB");
    }
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw FrameFileError(ErrorCode::bad_file, path, 0, "", "read error");
  return parse_frames<T>(text, path);
}

}  // namespace quatframe
