// quatframe frames: a time-stamped frame buffer for a running robot — tf2's BufferCore without ROS.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "error.hpp"
#include "interpolation.hpp"
#include "tolerance.hpp"
#include "transform.hpp"
#include "unit_quaternion.hpp"

#if defined(__GLIBC__)
#include <pthread.h>
#endif

namespace quatframe {

namespace detail {
#if defined(__GLIBC__)
/// A reader-writer lock that prefers writers: once a writer waits, new readers wait behind it, so
/// that readers looking up continuously cannot hold off a 1 kHz writer (glibc's default rwlock,
/// under std::shared_mutex, prefers readers). Not recursive: the buffer never takes it twice.
class ReadWriteLock {
 public:
  ReadWriteLock() {
    pthread_rwlockattr_t attributes{};
    pthread_rwlockattr_init(&attributes);
    pthread_rwlockattr_setkind_np(&attributes, PTHREAD_RWLOCK_PREFER_WRITER_NONRECURSIVE_NP);
    pthread_rwlock_init(&lock_, &attributes);
    pthread_rwlockattr_destroy(&attributes);
  }
  ReadWriteLock(const ReadWriteLock&) = delete;
  ReadWriteLock& operator=(const ReadWriteLock&) = delete;
  ReadWriteLock(ReadWriteLock&&) = delete;
  ReadWriteLock& operator=(ReadWriteLock&&) = delete;
  ~ReadWriteLock() { pthread_rwlock_destroy(&lock_); }
  void lock() { pthread_rwlock_wrlock(&lock_); }
  void unlock() { pthread_rwlock_unlock(&lock_); }
  void lock_shared() { pthread_rwlock_rdlock(&lock_); }
  void unlock_shared() { pthread_rwlock_unlock(&lock_); }

 private:
  pthread_rwlock_t lock_{};
};
#else
using ReadWriteLock = std::shared_mutex;
#endif
}  // namespace detail

/// A transform as the buffer returns it: which frames it joins, when it holds, and the transform.
struct StampedTransform {
  std::string target;  ///< the frame it carries coordinates into
  std::string source;  ///< the frame whose coordinates it takes
  /// The time it holds at; for a path of static links only, where no time applies, 0 and `timeless`.
  std::chrono::nanoseconds stamp{0};
  bool timeless = false;
  /// Carries source coordinates into target: rotation ^source_target q (source's attitude in
  /// target), translation = source's origin written in target. tf2's lookupTransform(target, source).
  RigidTransform<double> target_from_source = RigidTransform<double>::identity();
};

/// What can_transform answers: yes, or the error the lookup would raise (code and message).
struct Availability {
  bool ok = false;
  ErrorCode code = ErrorCode::unknown_frame;  ///< meaningful only when !ok
  std::string why;                            ///< empty when ok
  explicit operator bool() const noexcept { return ok; }
};

/// What set_transform did with a sample.
enum class Insert {
  added,     ///< stored
  replaced,  ///< a sample of the same frame at the same time was there: the new one replaced it
  too_old,   ///< older than the frame's window before its newest sample: not stored (tf2: TF_OLD_DATA)
};

/// tf2's BufferCore without ROS: named frames, each linked to a parent by a static transform or by
/// a time series of poses (each sample may name another parent: re-parenting over time), in any
/// order — a child before its parent, a root given a parent later. Lookups walk the tree at the
/// asked time and join the two frames through their lowest common ancestor, interpolating each
/// moving link (slerp, linear origin) between the two samples that bracket the time; they never
/// extrapolate.
///
/// Times are integer nanoseconds (as tf2's ros::Time), so that stamps compare exactly at any epoch;
/// every stamp from Time::min() to Time::max() is accepted, with no overflow in the arithmetic.
/// Each moving link keeps the samples within `cache_time` of its newest one (tf2's cache time,
/// 10 s by default; any positive duration up to Time::max()); memory per link is bounded by the
/// window times the rate.
///
/// Names: any non-empty string that does not start with '/'. tf2 refuses a leading slash (tf1's
/// namespace prefix, dropped in tf2); so does this buffer, with Error(bad_frame_name), so that a
/// name that would fail in ROS fails here first instead of naming a different frame.
///
/// Errors map one to one onto tf2's exceptions: Error(unknown_frame) ↔ tf2::LookupException,
/// Error(disconnected) ↔ tf2::ConnectivityException, Error(out_of_range) ↔
/// tf2::ExtrapolationException, Error(bad_frame_name), Error(non_finite), Error(not_unit),
/// Error(zero_norm), Error(cycle) (self transform, loops) ↔ tf2::InvalidArgumentException.
/// Every message names the frames and, for times, the asked time and the data's range.
///
/// Threads: every member function may be called from any number of threads at once. Writers
/// (set_*, remove_frame, clear) take the buffer's lock exclusively, lookups share it; a waiting
/// writer goes before new readers (with glibc), so continuous lookups cannot starve the writers;
/// the lock is held only inside this class's own code (no user callback runs under it). A lookup sees every
/// insert that returned before it started and none that started after it returned.
class FrameBuffer {
 public:
  using Time = std::chrono::nanoseconds;
  using Transform = RigidTransform<double>;
  /// The tag for "the latest time all links on the path have in common" (tf2's ros::Time(0)).
  struct Latest {};
  static constexpr Latest latest{};

  /// Throws Error(out_of_range) for a cache time ≤ 0 (nothing could be kept).
  explicit FrameBuffer(Time cache_time = std::chrono::seconds(10)) : cache_time_(cache_time) {
    if (cache_time.count() <= 0) {
      ::quatframe::detail::raise(ErrorCode::out_of_range,
                                 "cache time must be positive, got " + std::to_string(cache_time.count()) + " ns");
    }
  }

  /// Records the pose of `child` in `parent` at `stamp` (parent_from_child carries child
  /// coordinates into parent). Frames that are new are created. Throws, changing nothing:
  /// Error(bad_frame_name), Error(cycle) for child == parent, Error(needs_time) when child's link
  /// is static, and what check_unit_quaternion throws for the rotation (Error(non_finite) for the
  /// translation).
  [[nodiscard]] Insert set_transform(const std::string& parent, const std::string& child, Time stamp,
                                     const Transform& parent_from_child, double tol = default_tolerance<double>()) {
    const Transform pose = checked(parent, child, parent_from_child, tol);
    const std::unique_lock<detail::ReadWriteLock> lock(mutex_);
    if (const auto known_child = ids_.find(child); known_child != ids_.end()) {
      // Too old for the window: refused before anything (a new parent's name included) is added.
      const std::deque<Sample>& s = links_[known_child->second].samples;
      if (!s.empty() && stamp < oldest_kept(s.back().stamp)) return Insert::too_old;
    }
    const auto [parent_id, child_id] = link_ids(parent, child, Link::Kind::moving);
    Link& link = links_[child_id];
    link.kind = Link::Kind::moving;
    std::deque<Sample>& s = link.samples;
    Insert result = Insert::added;
    if (s.empty() || stamp > s.back().stamp) {
      s.push_back(Sample{stamp, parent_id, pose});  // the usual case: a new newest sample
    } else if (const auto it = first_not_before(s, stamp); it->stamp == stamp) {
      *it = Sample{stamp, parent_id, pose};
      result = Insert::replaced;
    } else {
      s.insert(it, Sample{stamp, parent_id, pose});
    }
    const Time keep_from = oldest_kept(s.back().stamp);
    while (s.size() > 1 && s.front().stamp < keep_from) s.pop_front();
    return result;
  }

  /// Sets (or updates) the static transform of `child` in `parent`, valid at all times. Throws as
  /// set_transform, and Error(needs_time) when child's link is moving.
  void set_static_transform(const std::string& parent, const std::string& child, const Transform& parent_from_child,
                            double tol = default_tolerance<double>()) {
    const Transform pose = checked(parent, child, parent_from_child, tol);
    const std::unique_lock<detail::ReadWriteLock> lock(mutex_);
    const auto [parent_id, child_id] = link_ids(parent, child, Link::Kind::fixed);
    Link& link = links_[child_id];
    link.kind = Link::Kind::fixed;
    link.fixed_parent = parent_id;
    link.fixed_pose = pose;
  }

  /// Forgets the link of `child` to its parent (its samples or its static transform); the frame's
  /// name stays known, frames below it keep their links to it. Throws Error(unknown_frame).
  void remove_frame(const std::string& child) {
    const std::unique_lock<detail::ReadWriteLock> lock(mutex_);
    const auto it = ids_.find(child);
    if (it == ids_.end()) ::quatframe::detail::raise(ErrorCode::unknown_frame, "frame '" + child + "' does not exist");
    links_[it->second] = Link{};
  }

  /// Forgets every link (tf2's clear); the names stay known.
  void clear() {
    const std::unique_lock<detail::ReadWriteLock> lock(mutex_);
    for (Link& link : links_) link = Link{};
  }

  /// Whether a transform ever named `name` (as parent or child) since construction.
  [[nodiscard]] bool frame_exists(const std::string& name) const {
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    return ids_.count(name) != 0;
  }
  /// Every name known, in the order they were first met.
  [[nodiscard]] std::vector<std::string> frame_names() const {
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    return names_;
  }
  /// How many samples the link of `name` holds now (0 for a static or no link). Throws Error(unknown_frame).
  [[nodiscard]] std::size_t sample_count(const std::string& name) const {
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    return links_[known(name)].samples.size();
  }
  /// The oldest and newest stamps of the samples of `name`'s link, or nothing for a static or no
  /// link. Throws Error(unknown_frame).
  [[nodiscard]] std::optional<std::pair<Time, Time>> time_range(const std::string& name) const {
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    const std::deque<Sample>& s = links_[known(name)].samples;
    if (s.empty()) return std::nullopt;
    return std::pair<Time, Time>(s.front().stamp, s.back().stamp);
  }
  /// The parent of `name` at time `t`, or nothing for a frame without a link then. Throws
  /// Error(unknown_frame).
  [[nodiscard]] std::optional<std::string> parent(const std::string& name, Time t) const {
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    Edge e;
    if (edge(known(name), &t, e) != Step::ok || e.parent == kNone) return std::nullopt;
    return names_[e.parent];
  }
  [[nodiscard]] Time cache_time() const noexcept { return cache_time_; }

  /// target_from_source at time t. Throws Error(unknown_frame), Error(disconnected), Error(out_of_range)
  /// (a moving link on the path has no samples bracketing t), Error(cycle) (links that loop).
  [[nodiscard]] StampedTransform lookup(const std::string& target, const std::string& source, Time t) const {
    StampedTransform out;
    Failure f;
    if (!resolve(target, source, &t, out, f)) ::quatframe::detail::raise(f.code, f.message);
    return out;
  }
  /// The same at the latest time all moving links on the path have in common (tf2's Time(0)); the
  /// result carries that time. A path of static links only is `timeless`. Throws as lookup.
  [[nodiscard]] StampedTransform lookup(const std::string& target, const std::string& source, Latest /*unused*/) const {
    StampedTransform out;
    Failure f;
    if (!resolve(target, source, nullptr, out, f)) ::quatframe::detail::raise(f.code, f.message);
    return out;
  }
  /// Time travel: target at target_time from source at source_time, through `fixed`, a frame that
  /// does not move between the two times (tf2's advanced lookupTransform): target_from_fixed at
  /// target_time ∘ fixed_from_source at source_time. Stamped with target_time. Throws as lookup.
  [[nodiscard]] StampedTransform lookup(const std::string& target, Time target_time, const std::string& source,
                                        Time source_time, const std::string& fixed) const {
    StampedTransform a, b;
    Failure f;
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    if (!resolve_locked(target, fixed, &target_time, a, f) || !resolve_locked(fixed, source, &source_time, b, f)) {
      ::quatframe::detail::raise(f.code, f.message);
    }
    a.source = source;
    a.target_from_source = a.target_from_source * b.target_from_source;
    return a;
  }

  /// lookup(target, source, t) without throwing for a missing frame or time: nothing then, and,
  /// when `why` is given, the error the lookup would raise in it. For loops that must not throw.
  [[nodiscard]] std::optional<StampedTransform> try_lookup(const std::string& target, const std::string& source, Time t,
                                                           Availability* why = nullptr) const {
    StampedTransform out;
    Failure f;
    if (resolve(target, source, &t, out, f)) return out;
    if (why != nullptr) *why = answer(false, f);
    return std::nullopt;
  }

  [[nodiscard]] std::optional<StampedTransform> try_lookup(const std::string& target, const std::string& source,
                                                           Latest /*unused*/, Availability* why = nullptr) const {
    StampedTransform out;
    Failure f;
    if (resolve(target, source, nullptr, out, f)) return out;
    if (why != nullptr) *why = answer(false, f);
    return std::nullopt;
  }

  /// Whether lookup(target, source, t) would succeed, and if not, the error it would raise. Never throws
  /// for a missing frame or time (it may throw std::bad_alloc).
  [[nodiscard]] Availability can_transform(const std::string& target, const std::string& source, Time t) const {
    StampedTransform out;
    Failure f;
    return answer(resolve(target, source, &t, out, f), f);
  }
  [[nodiscard]] Availability can_transform(const std::string& target, const std::string& source,
                                           Latest /*unused*/) const {
    StampedTransform out;
    Failure f;
    return answer(resolve(target, source, nullptr, out, f), f);
  }
  [[nodiscard]] Availability can_transform(const std::string& target, Time target_time, const std::string& source,
                                           Time source_time, const std::string& fixed) const {
    StampedTransform a, b;
    Failure f;
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    return answer(
        resolve_locked(target, fixed, &target_time, a, f) && resolve_locked(fixed, source, &source_time, b, f), f);
  }

  /// The latest time all moving links between the two frames have in common (tf2's
  /// getLatestCommonTime: the smallest newest stamp of the moving links below the lowest common
  /// ancestor), or nothing for a path of static links only. The time only: a lookup at it still
  /// fails when a link holds no samples around it (one sample at another time, say), as in tf2.
  /// Throws Error(unknown_frame), Error(disconnected), Error(cycle).
  [[nodiscard]] std::optional<Time> latest_common_time(const std::string& target, const std::string& source) const {
    StampedTransform out;
    Failure f;
    {
      const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
      if (!resolve_locked(target, source, nullptr, out, f, true)) ::quatframe::detail::raise(f.code, f.message);
    }
    if (out.timeless) return std::nullopt;
    return out.stamp;
  }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  struct Sample {
    Time stamp;
    std::uint32_t parent;
    Transform pose;
  };
  struct Link {
    enum class Kind { none, fixed, moving };
    Kind kind = Kind::none;
    std::uint32_t fixed_parent = kNone;
    Transform fixed_pose = Transform::identity();
    std::deque<Sample> samples;
  };
  /// One step up: the parent and parent_from_frame, at a time. `pose` points at the stored
  /// transform (static, or a sample at that very time), or at `interpolated`; not copyable.
  struct Edge {
    std::uint32_t parent = kNone;
    const Transform* pose = nullptr;
    Transform interpolated;
    Time newest{0};  // the newest stamp of a moving link
    bool moving = false;
    Edge() = default;
    Edge(const Edge&) = delete;
    Edge& operator=(const Edge&) = delete;
    Edge(Edge&&) = delete;
    Edge& operator=(Edge&&) = delete;
    ~Edge() = default;
  };
  enum class Step { ok, past, future };
  struct Failure {
    ErrorCode code = ErrorCode::unknown_frame;
    std::string message;
  };
  /// A frame on the way from source (or target) to its root, and frame_from_start up to it.
  struct Up {
    std::uint32_t frame;
    Transform frame_from_start;
    bool moving = false;  // whether the link into this frame (from the one before) moves
    Time newest{0};       // that link's newest stamp, when it moves
  };
  enum class Walk { root, met, failed };

  static Availability answer(bool ok, Failure& f) {
    if (ok) return {true, ErrorCode::unknown_frame, {}};
    return {false, f.code, std::move(f.message)};
  }

  static void check_name(const std::string& name, const char* role, const std::string& other) {
    if (name.empty()) {
      ::quatframe::detail::raise(ErrorCode::bad_frame_name,
                                 std::string("the ") + role + " frame name is empty (the other is '" + other + "')");
    }
    if (name.front() == '/') {
      ::quatframe::detail::raise(
          ErrorCode::bad_frame_name,
          std::string("the ") + role + " frame name '" + name +
              "' starts with '/': tf2 refuses it too (tf1's namespace prefix); write '" +
              name.substr(name.find_first_not_of('/') == std::string::npos ? name.size()
                                                                           : name.find_first_not_of('/')) +
              "'");
    }
  }
  static void check_names(const std::string& parent, const std::string& child) {
    check_name(parent, "parent", child);
    check_name(child, "child", parent);
    if (parent == child) {
      ::quatframe::detail::raise(ErrorCode::cycle, "frame '" + child + "' cannot be its own parent");
    }
  }
  /// The pose of a new link, checked (names, translation, rotation) and normalised.
  static Transform checked(const std::string& parent, const std::string& child, const Transform& t, double tol) {
    check_names(parent, child);
    const std::string where = " of '" + child + "' in '" + parent + "'";
    if (!detail::is_finite(t.translation.x()) || !detail::is_finite(t.translation.y()) ||
        !detail::is_finite(t.translation.z())) {
      ::quatframe::detail::raise(ErrorCode::non_finite, "translation" + where + " holds a NaN or an infinity");
    }
    if (const std::optional<ErrorCode> problem = unit_quaternion_problem(t.rotation, tol)) {
      const double norm = std::sqrt(t.rotation.squared_norm());
      ::quatframe::detail::raise(*problem, "rotation" + where + " is no unit quaternion: its norm is " +
                                               detail::str(norm) + " (tolerance " + detail::str(tol) + ")");
    }
    return {t.rotation.normalized(), t.translation};
  }

  /// The oldest stamp a link whose newest sample is at `newest` keeps: newest − cache_time_,
  /// saturated at Time::min() (cache_time_ > 0 may be up to Time::max(): no signed overflow).
  [[nodiscard]] Time oldest_kept(Time newest) const noexcept {
    const std::int64_t n = newest.count(), w = cache_time_.count();
    return n < std::numeric_limits<std::int64_t>::min() + w ? Time::min() : Time(n - w);
  }
  /// to − from in nanoseconds for from ≤ to, exact over the whole range of Time (up to 2⁶⁴ − 1).
  [[nodiscard]] static std::uint64_t distance(Time from, Time to) noexcept {
    return static_cast<std::uint64_t>(to.count()) - static_cast<std::uint64_t>(from.count());
  }

  /// Under the exclusive lock: the ids of parent and child, new names added — after refusing,
  /// with nothing added, a child whose link is of the other kind than `kind`.
  std::pair<std::uint32_t, std::uint32_t> link_ids(const std::string& parent, const std::string& child,
                                                   Link::Kind kind) {
    const auto it = ids_.find(child);
    if (it != ids_.end()) {
      const Link& link = links_[it->second];
      if (kind == Link::Kind::moving && link.kind == Link::Kind::fixed) {
        ::quatframe::detail::raise(ErrorCode::needs_time, "frame '" + child + "' has a static transform (in '" +
                                                              names_[link.fixed_parent] +
                                                              "'): remove_frame it before giving it samples");
      }
      if (kind == Link::Kind::fixed && link.kind == Link::Kind::moving) {
        ::quatframe::detail::raise(ErrorCode::needs_time, "frame '" + child +
                                                              "' is moving (it has samples): remove_frame it before "
                                                              "giving it a static transform");
      }
    }
    const std::uint32_t child_id = id_for(child);
    return {id_for(parent), child_id};
  }
  std::uint32_t id_for(const std::string& name) {
    const auto it = ids_.find(name);
    if (it != ids_.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(names_.size());
    names_.push_back(name);
    links_.emplace_back();
    ids_.emplace(name, id);
    return id;
  }
  [[nodiscard]] std::uint32_t known(const std::string& name) const {
    const auto it = ids_.find(name);
    if (it == ids_.end()) ::quatframe::detail::raise(ErrorCode::unknown_frame, "frame '" + name + "' does not exist");
    return it->second;
  }

  /// The first sample at or after t (lower_bound), searched from the newest end: lookups are
  /// mostly of recent times, so the steps grow 1, 2, 4, … back from the end before a binary search
  /// in the bracket found (O(log d) for a time d samples from the newest).
  template <typename Samples>  // std::deque<Sample>, const or not
  static auto first_not_before(Samples& s, Time t) -> decltype(s.begin()) {
    const auto before = [](const Sample& a, Time v) { return a.stamp < v; };
    std::size_t hi = s.size();  // s[hi] (if any) is known to be ≥ t
    std::size_t step = 1;
    while (hi > 0) {
      const std::size_t probe = hi > step ? hi - step : 0;
      if (s[probe].stamp < t) {
        return std::lower_bound(s.begin() + static_cast<std::ptrdiff_t>(probe) + 1,
                                s.begin() + static_cast<std::ptrdiff_t>(hi), t, before);
      }
      hi = probe;
      step *= 2;
    }
    return s.begin();
  }

  /// The link of `frame` at *t (at its newest sample when t is null).
  Step edge(std::uint32_t frame, const Time* t, Edge& e) const {
    const Link& link = links_[frame];
    e.moving = false;
    if (link.kind == Link::Kind::fixed) {
      e.parent = link.fixed_parent;
      e.pose = &link.fixed_pose;
      return Step::ok;
    }
    e.parent = kNone;
    if (link.kind == Link::Kind::none || link.samples.empty()) return Step::ok;  // a root (now)
    const std::deque<Sample>& s = link.samples;
    e.moving = true;
    e.newest = s.back().stamp;
    if (t == nullptr) {
      e.parent = s.back().parent;
      e.pose = &s.back().pose;
      return Step::ok;
    }
    if (*t < s.front().stamp) return Step::past;
    if (*t > s.back().stamp) return Step::future;
    const auto hi = first_not_before(s, *t);
    if (hi->stamp == *t) {
      e.parent = hi->parent;
      e.pose = &hi->pose;
      return Step::ok;
    }
    const Sample& a = *(hi - 1);
    const Sample& b = *hi;
    e.parent = a.parent;
    if (a.parent != b.parent) {
      // Re-parented between the two samples: no interpolation across parents; the earlier holds (tf2).
      e.pose = &a.pose;
      return Step::ok;
    }
    const double s01 = static_cast<double>(distance(a.stamp, *t)) / static_cast<double>(distance(a.stamp, b.stamp));
    e.interpolated = {slerp(a.pose.rotation, b.pose.rotation, s01),
                      a.pose.translation + s01 * (b.pose.translation - a.pose.translation)};
    e.pose = &e.interpolated;
    return Step::ok;
  }

  /// c_from_b ∘ b_from_a without renormalising the product (see path()).
  static Transform then(const Transform& c_from_b, const Transform& b_from_a) noexcept {
    return {c_from_b.rotation * b_from_a.rotation, c_from_b.apply_to_point(b_from_a.translation)};
  }

  /// A time in seconds, exactly: "4 s", "0.0002 s", "-1.5 s".
  [[nodiscard]] static std::string seconds(Time t) {
    const std::int64_t n = t.count();
    const std::uint64_t a = n < 0 ? 0 - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n);
    std::string out = (n < 0 ? "-" : "") + std::to_string(a / 1000000000U);
    std::string fraction = std::to_string(a % 1000000000U);
    fraction.insert(0, 9 - fraction.size(), '0');
    while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
    if (!fraction.empty()) out += "." + fraction;
    return out + " s";
  }

  /// Walks from `start` up at *t (newest samples when t is null), recording each frame and
  /// frame_from_start, until a root (Walk::root), a frame of `meet` (Walk::met; its index there in
  /// *met_at), or a link without data at *t or a loop (Walk::failed, and `f`), as tf2's walk.
  Walk walk_up(std::uint32_t start, const Time* t, std::vector<Up>& out, const std::vector<Up>* meet,
               std::size_t* met_at, const std::string& target, const std::string& source, Failure& f,
               bool compose) const {
    out.clear();
    out.push_back({start, Transform::identity(), false, Time{0}});
    std::uint32_t cur = start;
    Edge e;
    for (std::size_t depth = 0;; ++depth) {
      if (meet != nullptr) {
        for (std::size_t i = 0; i < meet->size(); ++i) {
          if ((*meet)[i].frame == cur) {
            *met_at = i;
            return Walk::met;
          }
        }
      }
      if (depth > links_.size()) {
        f = {ErrorCode::cycle, "the links above frame '" + names_[start] + "' form a loop (through '" + names_[cur] +
                                   "'), looking up '" + source + "' in '" + target + "'"};
        return Walk::failed;
      }
      const Step step = edge(cur, t, e);
      if (step != Step::ok) {
        const std::deque<Sample>& s = links_[cur].samples;
        f = {ErrorCode::out_of_range,
             "looking up '" + source + "' in '" + target + "' at " + seconds(*t) +
                 " would need extrapolation into the " + (step == Step::past ? "past" : "future") + ": frame '" +
                 names_[cur] + "' (in '" + names_[(step == Step::past ? s.front() : s.back()).parent] +
                 "') has data from " + seconds(s.front().stamp) + " to " + seconds(s.back().stamp)};
        return Walk::failed;
      }
      if (e.parent == kNone) return Walk::root;
      out.push_back(
          {e.parent, compose ? then(*e.pose, out.back().frame_from_start) : Transform::identity(), e.moving, e.newest});
      cur = e.parent;
    }
  }

  /// The latest common time of the path from source to target (the smallest newest stamp of the
  /// moving links below the lowest common ancestor), by a walk of frame ids along the newest
  /// samples' parents: no pose is read. false and `f` for no path or a loop.
  bool latest_along(std::uint32_t target, std::uint32_t source, Time* common, bool* any_moving,
                    const StampedTransform& names, Failure& f) const {
    struct Hop {
      std::uint32_t frame;
      bool moving;  // the link into this frame from the one before
      Time newest;
    };
    // The newest parent of a frame, whether its link moves, and its newest stamp.
    const auto up_from = [this](std::uint32_t frame, Hop& next) {
      const Link& link = links_[frame];
      if (link.kind == Link::Kind::fixed) {
        next = {link.fixed_parent, false, Time{0}};
        return true;
      }
      if (link.kind == Link::Kind::none || link.samples.empty()) return false;
      next = {link.samples.back().parent, true, link.samples.back().stamp};
      return true;
    };
    const auto loop = [&](std::uint32_t start) {
      f = {ErrorCode::cycle, "the links above frame '" + names_[start] + "' form a loop, looking up '" + names.source +
                                 "' in '" + names.target + "'"};
      return false;
    };
    thread_local std::vector<Hop> chain;
    chain.clear();
    chain.push_back({source, false, Time{0}});
    for (Hop next{}; up_from(chain.back().frame, next);) {
      if (chain.size() > links_.size()) return loop(source);
      chain.push_back(next);
    }
    Time lowest = Time::max();
    std::uint32_t cur = target;
    for (std::size_t depth = 0;; ++depth) {
      for (std::size_t i = 0; i < chain.size(); ++i) {
        if (chain[i].frame != cur) continue;
        for (std::size_t k = 1; k <= i; ++k) {
          if (chain[k].moving) {
            *any_moving = true;
            lowest = std::min(lowest, chain[k].newest);
          }
        }
        *common = lowest;
        return true;
      }
      Hop next{};
      if (!up_from(cur, next)) {
        f = {ErrorCode::disconnected, "frames '" + names.target + "' and '" + names.source + "' are not connected: '" +
                                          names.target + "' is in the tree of '" + names_[cur] + "', '" + names.source +
                                          "' in the tree of '" + names_[chain.back().frame] + "'"};
        return false;
      }
      if (depth > links_.size()) return loop(target);
      if (next.moving) {
        *any_moving = true;
        lowest = std::min(lowest, next.newest);
      }
      cur = next.frame;
    }
  }

  bool resolve(const std::string& target, const std::string& source, const Time* t, StampedTransform& out,
               Failure& f) const {
    const std::shared_lock<detail::ReadWriteLock> lock(mutex_);
    return resolve_locked(target, source, t, out, f);
  }

  /// target_from_source at *t, or at the latest common time when t is null (then only that time,
  /// not the transform, when `time_only`).
  bool resolve_locked(const std::string& target, const std::string& source, const Time* t, StampedTransform& out,
                      Failure& f, bool time_only = false) const {
    if (target == source) {
      // A frame and itself: the identity, known or not, at any time (as tf2 answers).
      out = StampedTransform{target, source, t ? *t : Time{0}, t == nullptr, Transform::identity()};
      return true;
    }
    const auto ti = ids_.find(target);
    const auto si = ids_.find(source);
    if (ti == ids_.end() || si == ids_.end()) {
      std::string m;
      if (ti == ids_.end()) m = "target frame '" + target + "' does not exist";
      if (si == ids_.end()) m += (m.empty() ? "" : "; ") + ("source frame '" + source + "' does not exist");
      f = {ErrorCode::unknown_frame, m};
      return false;
    }
    out.target = target;
    out.source = source;
    Time common = Time::max();
    bool any_moving = false;
    if (t != nullptr) return path(ti->second, si->second, t, out, f, &common, &any_moving);
    // The latest common time (tf2's Time(0)): the smallest newest stamp of the moving links
    // below the lowest common ancestor, found by a walk that composes nothing; then the lookup
    // at that time, or, for static links only, without one.
    if (!latest_along(ti->second, si->second, &common, &any_moving, out, f)) return false;
    if (time_only) {
      out.stamp = any_moving ? common : Time{0};
      out.timeless = !any_moving;
      return true;
    }
    if (!any_moving) {
      if (!path(ti->second, si->second, nullptr, out, f, &common, &any_moving)) return false;
      out.stamp = Time{0};
      out.timeless = true;
      return true;
    }
    const Time at = common;
    return path(ti->second, si->second, &at, out, f, &common, &any_moving);
  }

  /// target_from_source at *t through the lowest common ancestor, into out; the smallest newest
  /// stamp of the moving links on the way into *common.
  bool path(std::uint32_t target, std::uint32_t source, const Time* t, StampedTransform& out, Failure& f, Time* common,
            bool* any_moving, bool compose = true) const {
    thread_local std::vector<Up> up_source, up_target;
    Failure source_failure;
    std::size_t met_at = 0;
    const Walk from_source =
        walk_up(source, t, up_source, nullptr, nullptr, out.target, out.source, source_failure, compose);
    const Walk from_target = walk_up(target, t, up_target, &up_source, &met_at, out.target, out.source, f, compose);
    if (from_target != Walk::met) {
      // A source walk that stopped short may have met the target's above where it stopped: its
      // failure is the cause. Otherwise the target's walk checked every frame against the whole
      // source chain before using its link, so its failure is on the path.
      if (from_source == Walk::failed) {
        f = std::move(source_failure);
        return false;
      }
      if (from_target == Walk::failed) return false;
      f = {ErrorCode::disconnected, "frames '" + out.target + "' and '" + out.source + "' are not connected" +
                                        (t ? " at " + seconds(*t) : std::string()) + ": '" + out.target +
                                        "' is in the tree of '" + names_[up_target.back().frame] + "', '" + out.source +
                                        "' in the tree of '" + names_[up_source.back().frame] + "'"};
      return false;
    }
    const Time newest_seen = *common;
    Time lowest = newest_seen;
    for (std::size_t i = 1; i <= met_at; ++i) {
      if (up_source[i].moving) {
        *any_moving = true;
        lowest = std::min(lowest, up_source[i].newest);
      }
    }
    for (std::size_t j = 1; j < up_target.size(); ++j) {
      if (up_target[j].moving) {
        *any_moving = true;
        lowest = std::min(lowest, up_target[j].newest);
      }
    }
    *common = lowest;
    // The chains compose raw products (a walk is a handful of links, each rotation unit to
    // rounding); the result is renormalised once, as RigidTransform's product would each time.
    const Transform joined = then(up_target.back().frame_from_start.inverse(), up_source[met_at].frame_from_start);
    out.target_from_source = {renormalized(joined.rotation), joined.translation};
    if (t != nullptr) {
      out.stamp = *t;
      out.timeless = false;
    }
    return true;
  }

  Time cache_time_;
  mutable detail::ReadWriteLock mutex_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::uint32_t> ids_;
  std::vector<Link> links_;
};

}  // namespace quatframe
