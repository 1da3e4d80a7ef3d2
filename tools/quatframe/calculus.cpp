#include "calculus.hpp"

#include <istream>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <quatframe/alignment.hpp>
#include <quatframe/averaging.hpp>
#include <quatframe/interpolation.hpp>

namespace quatframe::tool {
namespace {

using Q = Quaternion<Real>;
using V = Vector3<Real>;

std::string quat_text(const Q& q) {
  std::string out;
  for (Real c : {q.w(), q.x(), q.y(), q.z()}) {
    if (!out.empty()) out += ' ';
    append_number(out, c);
  }
  return out;
}

nlohmann::json quat_json(const Q& q) {
  return nlohmann::json::array({json_number(q.w()), json_number(q.x()), json_number(q.y()), json_number(q.z())});
}

/// A unit quaternion from four numbers, checked against the tolerance and normalised.
Q unit_quaternion(Real w, Real x, Real y, Real z, Real tolerance) {
  const Q q(w, x, y, z);
  check_unit_quaternion(q, tolerance);
  return q.normalized();
}

/// Calls `each(line_number, numbers)` for every line of `in` that is not blank or a comment;
/// any exception from parsing or from `each` becomes InputError "line N: …".
template <typename F>
void for_each_line(std::istream& in, F&& each) {
  std::string line;
  std::vector<Real> numbers;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (is_blank_or_comment(line)) continue;
    try {
      parse_numbers_into(line, numbers);
      each(numbers);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("line {}: {}", line_number, e.what()));
    }
  }
  if (in.bad()) throw InputError("reading standard input failed");
}

}  // namespace

std::string run_slerp(const SlerpOptions& o) {
  if (o.values.size() != 8) {
    throw InputError(fmt::format("slerp takes 8 numbers (w1 x1 y1 z1 w2 x2 y2 z2), got {}", o.values.size()));
  }
  const auto& v = o.values;
  Q q1, q2;
  try {
    q1 = unit_quaternion(v[0], v[1], v[2], v[3], o.tolerance);
  } catch (const Error& e) {
    throw Error(e.code(), std::string("first quaternion: ") + e.what());
  }
  try {
    q2 = unit_quaternion(v[4], v[5], v[6], v[7], o.tolerance);
  } catch (const Error& e) {
    throw Error(e.code(), std::string("second quaternion: ") + e.what());
  }
  const Q q = canonical(slerp(q1, q2, o.t).normalized());
  if (o.json) return nlohmann::json{{"quat", quat_json(q)}, {"t", json_number(o.t)}}.dump();
  return quat_text(q);
}

void run_mean(const MeanOptions& o, std::istream& in, std::FILE* out) {
  ChordalMean<Real> chordal;
  std::vector<Q> all;
  std::vector<Real> weights;
  for_each_line(in, [&](const std::vector<Real>& n) {
    if (n.size() != 4 && n.size() != 5) {
      throw InputError(fmt::format("expected 4 numbers (w x y z) or 5 (w x y z weight), got {}", n.size()));
    }
    const Real weight = n.size() == 5 ? n[4] : Real(1);
    const Q q(n[0], n[1], n[2], n[3]);
    chordal.add(q, weight, o.tolerance);  // validates the quaternion and the weight
    if (o.geodesic) {
      all.push_back(q.normalized());
      weights.push_back(weight);
    }
  });
  Q mean;
  nlohmann::json j;
  if (o.geodesic) {
    if (all.empty()) throw InputError("no rotations to average on standard input");
    const GeodesicMean<Real> g = geodesic_mean(all, weights, 100, Real(-1), o.tolerance);
    if (!g.converged) {
      throw InputError(fmt::format("the geodesic mean did not converge in {} iterations (last step {} rad); the "
                                   "rotations may be spread over more than a half turn",
                                   g.iterations, number(g.last_step)));
    }
    mean = g.mean;
    j["method"] = "geodesic";
    j["iterations"] = g.iterations;
  } else {
    if (chordal.count() == 0) throw InputError("no rotations to average on standard input");
    mean = chordal.mean();
    j["method"] = "chordal";
  }
  std::string text;
  if (o.json) {
    j["quat"] = quat_json(mean);
    j["count"] = chordal.count();
    j["total_weight"] = json_number(chordal.total_weight());
    text = j.dump();
  } else {
    text = quat_text(mean);
  }
  write_all(out, text + "\n");
}

void run_align(const AlignOptions& o, std::istream& in, std::FILE* out) {
  std::vector<V> a, b;
  std::vector<Real> weights;
  for_each_line(in, [&](const std::vector<Real>& n) {
    if (n.size() != 6 && n.size() != 7) {
      throw InputError(
          fmt::format("expected 6 numbers (xA yA zA xB yB zB) or 7 (xA yA zA xB yB zB weight), got {}", n.size()));
    }
    const V va(n[0], n[1], n[2]), vb(n[3], n[4], n[5]);
    if (va.isZero(0) || vb.isZero(0)) throw InputError("a zero vector has no direction");
    const Real weight = n.size() == 7 ? n[6] : Real(1);
    if (!(weight >= 0)) throw InputError(fmt::format("weight {} is not a number ≥ 0", number(weight)));
    a.push_back(va);
    b.push_back(vb);
    weights.push_back(weight);
  });
  if (a.empty()) throw InputError("no directions to align on standard input");
  const Alignment<Real> r = align_directions(a, b, weights);
  std::string text;
  if (o.json) {
    nlohmann::json j{{"quat", quat_json(r.rotation)}, {"rssd", json_number(r.rssd)}, {"unique", r.unique},
                     {"count", a.size()}};
    if (r.covariance) {
      const auto& c = *r.covariance;
      j["covariance"] = nlohmann::json::array();
      for (int row = 0; row < 3; ++row) {
        j["covariance"].push_back({json_number(c(row, 0)), json_number(c(row, 1)), json_number(c(row, 2))});
      }
    } else {
      j["covariance"] = nullptr;
    }
    text = j.dump() + "\n";
  } else {
    text = quat_text(r.rotation) + "\n# rssd " + number(r.rssd) + "\n";
    if (!r.unique) {
      text += "# not unique: every direction lies on one line, so any turn about it fits as well; this is the "
              "smallest rotation\n";
    }
  }
  write_all(out, text);
}

}  // namespace quatframe::tool
