// quatframe frames: a runtime tree of named frames, static or moving, for frames known only as data.
#pragma once

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "interpolation.hpp"
#include "transform.hpp"

namespace quatframe {

namespace detail {
template <typename Tag, typename = void>
struct has_frame_name : std::false_type {};
template <typename Tag>
struct has_frame_name<Tag, std::void_t<decltype(std::string(Tag::name))>> : std::true_type {};

/// The run-time name of a frame tag: its static member `name`.
template <typename Tag>
std::string frame_name() {
  static_assert(has_frame_name<Tag>::value,
                "quatframe: a frame tag used with the frame graph carries its run-time name: "
                "struct Base { static constexpr const char* name = \"base\"; };");
  if constexpr (has_frame_name<Tag>::value) {
    return std::string(Tag::name);
  } else {
    return {};
  }
}
}  // namespace detail

/// One frame as the graph lists it.
struct FrameInfo {
  std::string name;
  std::string parent;  ///< empty for a root
  bool moving;         ///< defined by a time series of transforms
  int depth;           ///< 0 for a root
};

/// Named frames in a forest: each frame but a root is defined relative to its parent by
/// `parent_from_frame`, a RigidTransform whose rotation is ^frame_parent q (it carries the
/// frame's coordinates into the parent: the frame's attitude in its parent) and whose
/// translation is the frame's origin written in the parent — a pose of the frame in its parent,
/// as tf2 stores it. A frame is static or moving (a time series of such poses, kept for a
/// bounded time window). Lookups join any two frames of the same tree through their lowest
/// common ancestor.
///
/// Every mutating call validates first and changes nothing when it throws.
template <typename T = double>
class BasicFrameGraph {
 public:
  using Transform = RigidTransform<T>;

  /// Adds a root frame (no parent). Throws Error(duplicate_frame) or, for an empty name,
  /// Error(unknown_frame).
  void add_root(const std::string& name) {
    check_new_name(name);
    Node n;
    n.depth = 0;
    nodes_.emplace(name, std::move(n));
    order_.push_back(name);
  }

  /// Adds a static frame under `parent`. Throws Error(duplicate_frame), Error(unknown_frame) for
  /// an unknown parent, Error(cycle) when a frame is its own parent, and what
  /// check_unit_quaternion throws for the rotation (non-finite translation: Error(non_finite)).
  void add_frame(const std::string& name, const std::string& parent, const Transform& parent_from_frame,
                 const T& tol = default_tolerance<T>()) {
    check_new_child(name, parent);
    Node n;
    n.parent = parent;
    n.depth = nodes_.at(parent).depth + 1;
    n.fixed = checked(parent_from_frame, tol);
    nodes_.emplace(name, std::move(n));
    order_.push_back(name);
  }

  /// Adds a moving frame under `parent`, with no samples yet; samples older than `window`
  /// seconds before the newest are dropped (a window ≤ 0 or infinite keeps all).
  void add_moving_frame(const std::string& name, const std::string& parent, const T& window) {
    check_new_child(name, parent);
    if (std::isnan(static_cast<double>(detail::plain_value(window)))) {
      ::quatframe::detail::raise(ErrorCode::non_finite, "window of frame '" + name + "' is NaN");
    }
    Node n;
    n.parent = parent;
    n.depth = nodes_.at(parent).depth + 1;
    n.moving = true;
    n.window = window;
    nodes_.emplace(name, std::move(n));
    order_.push_back(name);
  }

  /// Records the pose of moving frame `name` in its parent at `time` (seconds; any order: in
  /// increasing order each insert is O(1), an older one is inserted in place). Throws
  /// Error(unknown_frame), Error(needs_time) for a static frame, Error(non_finite), the rotation's
  /// check, and Error(not_increasing) for a time the frame already has a sample at (the first
  /// stays: two poses at one time are a mistake in the data, never silently one of them).
  void add_sample(const std::string& name, const T& time, const Transform& parent_from_frame,
                  const T& tol = default_tolerance<T>()) {
    Node& n = node(name);
    if (!n.moving)
      ::quatframe::detail::raise(ErrorCode::needs_time, "frame '" + name + "' is static: it takes no samples");
    detail::require_finite("sample time", time);
    const Transform t = checked(parent_from_frame, tol);
    if (n.samples.empty() || n.samples.back().time < time) {
      n.samples.push_back(Sample{time, t});  // the usual case, and the frames file's: in order
    } else {
      auto it = std::lower_bound(n.samples.begin(), n.samples.end(), time,
                                 [](const Sample& s, const T& value) { return s.time < value; });
      if (it != n.samples.end() && it->time == time) {
        ::quatframe::detail::raise(ErrorCode::not_increasing,
                                   "moving frame '" + name + "' already has a sample at time " + detail::str(time) +
                                       ": each sample needs its own time");
      }
      n.samples.insert(it, Sample{time, t});
    }
    if (n.window > T(0) && detail::is_finite(n.window)) {
      const T oldest_kept = n.samples.back().time - n.window;
      while (n.samples.size() > 1 && n.samples.front().time < oldest_kept) n.samples.pop_front();
    }
  }

  [[nodiscard]] bool contains(const std::string& name) const { return nodes_.count(name) != 0; }
  /// The parent's name, empty for a root. Throws Error(unknown_frame).
  [[nodiscard]] const std::string& parent(const std::string& name) const { return node(name).parent; }
  /// How many samples a moving frame holds now (0 for a static frame).
  [[nodiscard]] std::size_t sample_count(const std::string& name) const { return node(name).samples.size(); }
  /// The time range [first, last] of a moving frame's samples. Throws Error(out_of_range) when empty.
  [[nodiscard]] std::pair<T, T> time_range(const std::string& name) const {
    const Node& n = node(name);
    if (n.samples.empty())
      ::quatframe::detail::raise(ErrorCode::out_of_range, "moving frame '" + name + "' has no samples");
    return {n.samples.front().time, n.samples.back().time};
  }

  /// The latest time at which every moving frame on the path between the two has data: the
  /// smallest of their newest sample times, over the frames below the lowest common ancestor
  /// (tf2's latest common time); nothing when the path holds no moving frame. Throws
  /// Error(unknown_frame), Error(disconnected), and Error(out_of_range) for a moving frame
  /// without samples.
  [[nodiscard]] std::optional<T> latest_common_time(const std::string& target, const std::string& source) const {
    const std::string lca = common_ancestor(target, source);
    std::optional<T> latest;
    for (const std::string& start : {source, target}) {
      for (std::string cur = start; cur != lca; cur = node(cur).parent) {
        const Node& n = node(cur);
        if (!n.moving) continue;
        if (n.samples.empty()) {
          ::quatframe::detail::raise(ErrorCode::out_of_range, "moving frame '" + cur + "' has no samples");
        }
        const T newest = n.samples.back().time;
        if (!latest || newest < *latest) latest = newest;
      }
    }
    return latest;
  }

  /// Every frame, each tree depth first from its root, children in the order they were added.
  /// O(n log n) time and O(n) memory for n frames, at any depth (no recursion).
  [[nodiscard]] std::vector<FrameInfo> frames() const {
    // The children of each frame (indices into order_), built once; then a depth-first walk with
    // an explicit stack of (frame, next child to visit).
    std::unordered_map<std::string, std::size_t> index;
    index.reserve(order_.size());
    for (std::size_t i = 0; i < order_.size(); ++i) index.emplace(order_[i], i);
    std::vector<std::vector<std::size_t>> children(order_.size());
    std::vector<std::size_t> roots;
    for (std::size_t i = 0; i < order_.size(); ++i) {
      const std::string& parent = node(order_[i]).parent;
      if (parent.empty()) {
        roots.push_back(i);
      } else {
        children[index.at(parent)].push_back(i);
      }
    }
    std::vector<FrameInfo> out;
    out.reserve(order_.size());
    std::vector<std::pair<std::size_t, std::size_t>> stack;
    const auto visit = [&](std::size_t i) {
      const Node& n = node(order_[i]);
      out.push_back({order_[i], n.parent, n.moving, n.depth});
      stack.emplace_back(i, 0);
    };
    for (const std::size_t root : roots) {
      visit(root);
      while (!stack.empty()) {
        auto& [frame, next] = stack.back();
        if (next == children[frame].size()) {
          stack.pop_back();
          continue;
        }
        visit(children[frame][next++]);  // may reallocate the stack: frame and next are not used after
      }
    }
    return out;
  }

  /// target_from_source: carries source coordinates into target (rotation ^source_target q,
  /// translation = source's origin in target). Static frames only on the path; throws
  /// Error(unknown_frame), Error(disconnected) for frames in separate trees, Error(needs_time)
  /// when the path holds a moving frame.
  [[nodiscard]] Transform lookup(const std::string& target, const std::string& source) const {
    return lookup_impl(target, source, nullptr, Extrapolation::refuse);
  }
  // Typed forms, for frame tags that carry their run-time name (`static constexpr const char*
  // name = "base";`): the names come from the tags, the results are FrameTransform<To, From>.

  /// Adds the static frame Child under Parent from the pose FrameTransform<Parent, Child> (it
  /// carries Child coordinates into Parent). Throws as add_frame.
  template <typename Parent, typename Child>
  void add_frame(const FrameTransform<Parent, Child, T>& parent_from_child, const T& tol = default_tolerance<T>()) {
    add_frame(detail::frame_name<Child>(), detail::frame_name<Parent>(), parent_from_child.rigid_transform(), tol);
  }
  /// Records the pose FrameTransform<Parent, Child> of the moving frame Child at `time`; Parent must
  /// be the parent the graph has for it (Error(unknown_frame) otherwise). Throws as add_sample.
  template <typename Parent, typename Child>
  void add_sample(const T& time, const FrameTransform<Parent, Child, T>& parent_from_child,
                  const T& tol = default_tolerance<T>()) {
    const std::string child = detail::frame_name<Child>();
    const std::string parent_name = detail::frame_name<Parent>();
    if (node(child).parent != parent_name) {
      ::quatframe::detail::raise(ErrorCode::unknown_frame, "frame '" + child + "' has parent '" + node(child).parent +
                                                               "', not '" + parent_name + "'");
    }
    add_sample(child, time, parent_from_child.rigid_transform(), tol);
  }
  /// FrameTransform<To, From>: carries From coordinates into To. Throws as lookup(target, source).
  template <typename To, typename From>
  [[nodiscard]] FrameTransform<To, From, T> lookup() const {
    return FrameTransform<To, From, T>::from_rigid_transform(
        lookup(detail::frame_name<To>(), detail::frame_name<From>()));
  }
  /// The same at `time`. Throws as lookup(target, source, time, extrapolation).
  template <typename To, typename From>
  [[nodiscard]] FrameTransform<To, From, T> lookup(const T& time,
                                                   Extrapolation extrapolation = Extrapolation::refuse) const {
    return FrameTransform<To, From, T>::from_rigid_transform(
        lookup(detail::frame_name<To>(), detail::frame_name<From>(), time, extrapolation));
  }

  /// The same at `time`, interpolating moving frames (slerp for rotation, linear for origin)
  /// and refusing times outside their data unless `extrapolation` allows it.
  [[nodiscard]] Transform lookup(const std::string& target, const std::string& source, const T& time,
                                 Extrapolation extrapolation = Extrapolation::refuse) const {
    detail::require_finite("lookup time", time);
    return lookup_impl(target, source, &time, extrapolation);
  }

 private:
  struct Sample {
    T time;
    Transform pose;
  };
  struct Node {
    std::string parent;
    int depth = 0;
    bool moving = false;
    Transform fixed = Transform::identity();
    std::deque<Sample> samples;
    T window = T(0);
  };

  [[nodiscard]] static Transform checked(const Transform& t, const T& tol) {
    check_unit_quaternion(t.rotation, tol);
    detail::require_finite("origin", t.translation.x(), t.translation.y(), t.translation.z());
    return {t.rotation.normalized(), t.translation};
  }

  void check_new_name(const std::string& name) const {
    if (name.empty()) ::quatframe::detail::raise(ErrorCode::unknown_frame, "a frame needs a name");
    if (name.front() == '/') {
      // As tf2 (and quatframe's FrameBuffer): a leading '/' was tf1's namespace prefix.
      ::quatframe::detail::raise(ErrorCode::bad_frame_name,
                                 "frame name '" + name +
                                     "' starts with '/': tf2 refuses it too (tf1's "
                                     "namespace prefix); write '" +
                                     name.substr(std::min(name.find_first_not_of('/'), name.size())) + "'");
    }
    if (contains(name)) ::quatframe::detail::raise(ErrorCode::duplicate_frame, "frame '" + name + "' is defined twice");
  }
  void check_new_child(const std::string& name, const std::string& parent) const {
    check_new_name(name);
    if (name == parent) ::quatframe::detail::raise(ErrorCode::cycle, "frame '" + name + "' cannot be its own parent");
    if (!contains(parent)) {
      ::quatframe::detail::raise(ErrorCode::unknown_frame,
                                 "parent '" + parent + "' of frame '" + name + "' is not defined");
    }
  }

  [[nodiscard]] const Node& node(const std::string& name) const {
    const auto it = nodes_.find(name);
    if (it == nodes_.end())
      ::quatframe::detail::raise(ErrorCode::unknown_frame, "unknown frame '" + name + "'" + known_names());
    return it->second;
  }
  Node& node(const std::string& name) {
    return const_cast<Node&>(static_cast<const BasicFrameGraph&>(*this).node(name));
  }
  [[nodiscard]] std::string known_names() const {
    if (order_.empty()) return " (the graph is empty)";
    std::string out = " (known:";
    for (std::size_t i = 0; i < order_.size() && i < 12; ++i) out += " " + order_[i];
    return out + (order_.size() > 12 ? " …)" : ")");
  }

  /// parent_from_frame of one edge, at a time if it moves.
  [[nodiscard]] Transform edge(const std::string& name, const Node& n, const T* time,
                               Extrapolation extrapolation) const {
    if (!n.moving) return n.fixed;
    if (time == nullptr) {
      ::quatframe::detail::raise(ErrorCode::needs_time, "frame '" + name + "' moves: the lookup needs a time");
    }
    if (n.samples.empty())
      ::quatframe::detail::raise(ErrorCode::out_of_range, "moving frame '" + name + "' has no samples");
    const T t = *time;
    const T first = n.samples.front().time, last = n.samples.back().time;
    const bool outside = t < first || t > last;
    if (outside && extrapolation == Extrapolation::refuse) {
      ::quatframe::detail::raise(ErrorCode::out_of_range, "time " + detail::str(t) + " is outside the data of frame '" +
                                                              name + "': [" + detail::str(first) + ", " +
                                                              detail::str(last) + "]");
    }
    if (n.samples.size() == 1) return n.samples.front().pose;
    // The bracketing pair, or the nearest pair when extrapolating.
    auto hi = std::lower_bound(n.samples.begin(), n.samples.end(), t,
                               [](const Sample& s, const T& value) { return s.time < value; });
    if (hi != n.samples.end() && hi->time == t) return hi->pose;
    if (hi == n.samples.begin()) ++hi;
    if (hi == n.samples.end()) --hi;
    const Sample& a = *(hi - 1);
    const Sample& b = *hi;
    // s = (t − a) / (b − a) in halves when a difference overflows (samples at ∓1e308); the origin
    // as (1 − s)·a + s·b, which cannot overflow for s in [0, 1]; the rotation renormalised, since
    // far extrapolation (s ~ 1e23 for samples 5e-324 s apart) leaves slerp's weights inconsistent.
    T num = t - a.time, den = b.time - a.time;
    if (!detail::is_finite(num) || !detail::is_finite(den)) {
      num = t / T(2) - a.time / T(2);
      den = b.time / T(2) - a.time / T(2);
    }
    const T s = num / den;
    const auto too_far = [&] {
      ::quatframe::detail::raise(ErrorCode::out_of_range, "time " + detail::str(t) +
                                                              " is too far outside the data of frame '" + name + "' (" +
                                                              detail::str(a.time) + " and " + detail::str(b.time) +
                                                              "): the extrapolated pose overflows");
    };
    if (!detail::is_finite(s)) too_far();
    const Transform raw{slerp(a.pose.rotation, b.pose.rotation, s),
                        (T(1) - s) * a.pose.translation + s * b.pose.translation};
    if (!all_finite(raw) || !(raw.rotation.squared_norm() > T(0))) too_far();
    return {raw.rotation.normalized(), raw.translation};
  }

  [[nodiscard]] static bool all_finite(const Transform& x) {
    return detail::is_finite(x.rotation.w()) && detail::is_finite(x.rotation.x()) &&
           detail::is_finite(x.rotation.y()) && detail::is_finite(x.rotation.z()) &&
           detail::is_finite(x.translation.x()) && detail::is_finite(x.translation.y()) &&
           detail::is_finite(x.translation.z());
  }

  /// ancestor_from_frame along the chain from `name` up to (not including) `ancestor`.
  [[nodiscard]] Transform up_to(const std::string& name, const std::string& ancestor, const T* time,
                                Extrapolation ex) const {
    Transform acc = Transform::identity();
    const std::string* cur = &name;  // names stay put in nodes_: walk by pointer, copy nothing
    while (*cur != ancestor) {
      const Node& n = node(*cur);
      acc = edge(*cur, n, time, ex) * acc;
      cur = &n.parent;
    }
    return acc;
  }

  [[nodiscard]] Transform lookup_impl(const std::string& target, const std::string& source, const T* time,
                                      Extrapolation ex) const {
    const std::string a = common_ancestor(target, source);
    const Transform lca_from_source = up_to(source, a, time, ex);
    const Transform lca_from_target = up_to(target, a, time, ex);
    Transform out = lca_from_target.inverse() * lca_from_source;
    if (!all_finite(out)) {
      // Origins near the largest double add up past it: an error, not an infinite origin.
      ::quatframe::detail::raise(ErrorCode::non_finite, "the origin of frame '" + source + "' in frame '" + target +
                                                            "' overflows (the origins on the way add up past " +
                                                            detail::str((std::numeric_limits<double>::max)()) + ")");
    }
    return out;
  }

  /// The lowest common ancestor: walk the deeper one up until the two meet. Throws
  /// Error(unknown_frame), Error(disconnected).
  [[nodiscard]] std::string common_ancestor(const std::string& target, const std::string& source) const {
    const Node* na = &node(source);
    const Node* nb = &node(target);
    const std::string* a = &source;
    const std::string* b = &target;
    while (na->depth > nb->depth) {
      a = &na->parent;
      na = &node(*a);
    }
    while (nb->depth > na->depth) {
      b = &nb->parent;
      nb = &node(*b);
    }
    while (*a != *b) {
      if (na->parent.empty() || nb->parent.empty()) {
        ::quatframe::detail::raise(ErrorCode::disconnected, "frames '" + source + "' and '" + target +
                                                                "' are in separate trees (roots '" + root_of(source) +
                                                                "' and '" + root_of(target) + "')");
      }
      a = &na->parent;
      b = &nb->parent;
      na = &node(*a);
      nb = &node(*b);
    }
    return *a;
  }

  [[nodiscard]] std::string root_of(std::string name) const {
    while (!node(name).parent.empty()) name = node(name).parent;
    return name;
  }

  std::map<std::string, Node> nodes_;
  std::vector<std::string> order_;  // insertion order
};

using FrameGraph = BasicFrameGraph<double>;

}  // namespace quatframe
