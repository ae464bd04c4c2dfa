// The C++ benchmark: rigidmotion's generated kernels (cpp/include/rigidmotion) against Eigen's
// geometry module, on the six rotation tasks of the Python benchmark (benchmarks/README.md).
//
//   bench --cases hard_cases.tsv --output results-cpp.json [--n 1000000] [--repeats 15]
//
// Speed. Each task gets N random items from a fixed seed, with the distributions of the Python
// benchmark's timing inputs (rmbench.cases.timing_inputs; another generator, so not the same
// numbers): uniformly distributed rotations as unit quaternions with both signs of w, their
// active matrices in double, their minimal rotation vectors, normally distributed vectors.
// Each library reads its own types: rigidmotion's quaternions are Eigen::Vector4d [w, x, y, z],
// Eigen's are Eigen::Quaterniond holding the same rotations; matrices and vectors are
// Eigen::Matrix3d and Eigen::Vector3d for both. Every input and output is a std::vector of
// N items, the outputs allocated and written once before timing. A sample is one loop over the
// N items, timed with std::chrono::steady_clock; the samples of rigidmotion, Eigen and the
// floor are interleaved, and the time of each is the best of its samples. The outputs stay in
// memory and are summed after the timing (the checksums of the file), so no loop can be
// optimised away. The floor is a loop that reads the task's inputs and writes its outputs with
// one sum per item: the cost of streaming the task's bytes once.
//
// Agreement. Before timing, every output of rigidmotion is compared with Eigen's on the same
// item (quaternions up to sign, rotation vectors up to the other direction of the axis at pi);
// a difference above 1e-12 stops the program with no file written.
//
// Accuracy. Both libraries on the hard cases of the Python benchmark, read from
// hard_cases.tsv (written by hard_cases.py with the references of tests/reference.py, in long
// double): per item the largest absolute entry error against the nearest output accepted as
// exact, the largest of them, and the case where it occurs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <rigidmotion/axis_angle.hpp>
#include <rigidmotion/euler_parameters.hpp>
#include <rigidmotion/quaternion.hpp>
#include <rigidmotion/quaternion_rotation.hpp>

#ifndef RMBENCH_FLAGS
#define RMBENCH_FLAGS "unknown"
#endif

namespace {

namespace g = rigidmotion::generated;
using V3 = Eigen::Vector3d;
using V4 = Eigen::Vector4d;
using M3 = Eigen::Matrix3d;
using Q = Eigen::Quaterniond;
using Values = std::vector<double>;

// The Python benchmark's seed (benchmarks/run.py), for another generator.
constexpr std::uint64_t SEED = 20260101;
// rigidmotion and Eigen must agree to this on every random item before anything is timed.
constexpr double AGREEMENT = 1e-12;
constexpr double PI = 3.141592653589793;

const char* const TASKS[] = {"q2m", "m2q", "mul", "rv2m", "m2rv", "rotate"};

// -- an item's values: matrices row by row, quaternions [w, x, y, z] -------------------------

Values values(const V3& x) { return {x(0), x(1), x(2)}; }
Values values(const V4& x) { return {x(0), x(1), x(2), x(3)}; }
Values values(const Q& x) { return {x.w(), x.x(), x.y(), x.z()}; }
Values values(const M3& x) {
  return {x(0, 0), x(0, 1), x(0, 2), x(1, 0), x(1, 1), x(1, 2), x(2, 0), x(2, 1), x(2, 2)};
}

V4 quat_at(const Values& x, std::size_t k) { return V4(x[k], x[k + 1], x[k + 2], x[k + 3]); }
V3 vector_at(const Values& x, std::size_t k) { return V3(x[k], x[k + 1], x[k + 2]); }
M3 matrix_at(const Values& x) {
  M3 m;
  m << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
  return m;
}
Q eigen_quat(const V4& q) { return Q(q(0), q(1), q(2), q(3)); }

double max_abs_diff(const Values& a, const Values& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, std::fabs(a[k] - b[k]));
  }
  return d;
}

// The difference of two outputs of a task that describe the same result: quaternions up to
// sign, rotation vectors also against the other direction of the axis (r - 2 pi r/|r|), which
// is minimal too where the angle is within rounding of pi.
double distance(const std::string& task, const Values& a, const Values& b) {
  double d = max_abs_diff(a, b);
  if (task == "m2q") {
    Values minus(b.size());
    std::transform(b.begin(), b.end(), minus.begin(), [](double x) { return -x; });
    d = std::min(d, max_abs_diff(a, minus));
  } else if (task == "m2rv") {
    const double t = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if (t > 0) {
      Values other(b.size());
      std::transform(b.begin(), b.end(), other.begin(),
                     [t](double x) { return x - 2 * PI * x / t; });
      d = std::min(d, max_abs_diff(a, other));
    }
  }
  return d;
}

// -- random inputs (rmbench.cases.timing_inputs) ----------------------------------------------

std::vector<V4> random_quaternions(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> normal;
  std::vector<V4> q(n);
  for (auto& x : q) {
    x = V4(normal(rng), normal(rng), normal(rng), normal(rng));
    x /= x.norm();
  }
  return q;
}

std::vector<V3> random_vectors(std::mt19937_64& rng, std::size_t n) {
  std::normal_distribution<double> normal;
  std::vector<V3> v(n);
  for (auto& x : v) {
    x = V3(normal(rng), normal(rng), normal(rng));
  }
  return v;
}

// Active matrices of unit quaternions in double, as rmbench.cases._matrices64 computes them.
std::vector<M3> matrices(const std::vector<V4>& q) {
  std::vector<M3> R(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double w = q[i](0), x = q[i](1), y = q[i](2), z = q[i](3);
    R[i] << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
        2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
        2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
  }
  return R;
}

// Minimal rotation vectors (angle in [0, pi]) of unit quaternions (rmbench.cases.rotvec_from_quat).
std::vector<V3> rotvecs(const std::vector<V4>& q) {
  std::vector<V3> r(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const V4 p = q[i](0) < 0 ? V4(-q[i]) : q[i];
    const V3 v = p.tail<3>();
    const double s = v.norm();
    r[i] = s > 0 ? V3(v * (2 * std::atan2(s, p(0)) / s)) : V3(2 * v);
  }
  return r;
}

std::vector<Q> as_eigen(const std::vector<V4>& q) {
  std::vector<Q> out(q.size());
  std::transform(q.begin(), q.end(), out.begin(), eigen_quat);
  return out;
}

// -- the calls of each library on one item --------------------------------------------------

M3 eigen_rv2m(const V3& r) {
  // AngleAxisd needs a unit axis: the zero vector, whose axis is undefined, is the identity.
  const double angle = r.norm();
  if (angle > 0) {
    return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  }
  return M3::Identity();
}

V3 eigen_m2rv(const M3& R) {
  const Eigen::AngleAxisd a(R);
  return a.angle() * a.axis();
}

// -- the hard cases (hard_cases.tsv) --------------------------------------------------------

struct HardCase {
  Values inputs;
  std::vector<std::vector<long double>> accepted;
  std::string label;
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) {
    out.push_back(field);
  }
  return out;
}

template <typename T>
std::vector<T> numbers(const std::string& text) {
  std::vector<T> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const T x = std::is_same_v<T, double> ? T(std::strtod(token.c_str(), &end))
                                          : T(std::strtold(token.c_str(), &end));
    if (end == token.c_str() || *end != '\0') {
      throw std::runtime_error("not a number: " + token);
    }
    out.push_back(x);
  }
  return out;
}

std::map<std::string, std::vector<HardCase>> read_hard_cases(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read " + path);
  }
  std::map<std::string, std::vector<HardCase>> out;
  std::string line, task;
  std::size_t items = 0, n_in = 0, n_out = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    if (line.rfind("task ", 0) == 0) {
      std::istringstream head(line.substr(5));
      head >> task >> items >> n_in >> n_out;
      out[task].reserve(items);
      continue;
    }
    const auto fields = split(line, '\t');
    if (task.empty() || fields.size() < 3) {
      throw std::runtime_error("malformed line in " + path + ": " + line);
    }
    HardCase c{numbers<double>(fields.front()), {}, fields.back()};
    for (std::size_t k = 1; k + 1 < fields.size(); ++k) {
      c.accepted.push_back(numbers<long double>(fields[k]));
    }
    bool sizes_ok = c.inputs.size() == n_in;
    for (const auto& a : c.accepted) {
      sizes_ok = sizes_ok && a.size() == n_out;
    }
    if (!sizes_ok) {
      throw std::runtime_error("wrong number of values in " + path + ": " + line);
    }
    out[task].push_back(std::move(c));
  }
  for (const auto& entry : out) {
    if (entry.second.empty()) {
      throw std::runtime_error("a task without cases in " + path);
    }
  }
  return out;
}

// -- measuring ------------------------------------------------------------------------------

// One library's call of a task: a timed loop over the N items (returning how many items its
// guard refused), an item's output after the loop, and the call on the inputs of a hard case
// (false where refused).
struct Call {
  std::string call;
  std::function<long()> loop;
  std::function<Values(std::size_t)> output;
  std::function<bool(const Values&, Values&)> one;
};

struct Timing {
  std::vector<double> ns_per_item;
  long refused = 0;
  double checksum = 0;
  double best() const { return *std::min_element(ns_per_item.begin(), ns_per_item.end()); }
  double median() const {
    std::vector<double> s = ns_per_item;
    std::sort(s.begin(), s.end());
    return s.size() % 2 ? s[s.size() / 2] : (s[s.size() / 2 - 1] + s[s.size() / 2]) / 2;
  }
};

struct Accuracy {
  std::size_t n = 0;
  long double max_error = 0;
  std::string worst_case;
  long nonfinite = 0;
  long refused = 0;
  double max_angle_minus_pi = -std::numeric_limits<double>::infinity();
};

struct TaskResult {
  std::string name;
  std::string rm_call, eigen_call;
  Timing rm, eigen, floor;
  double max_difference = 0;
  Accuracy rm_hard, eigen_hard;
};

double time_loop(const std::function<long()>& loop, std::size_t n, long& refused) {
  const auto start = std::chrono::steady_clock::now();
  refused = loop();
  const auto stop = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(stop - start).count() / double(n);
}

Accuracy hard_accuracy(const std::string& task, const Call& c, const std::vector<HardCase>& cases) {
  Accuracy a;
  a.n = cases.size();
  for (const auto& hc : cases) {
    Values out;
    long double err = std::numeric_limits<long double>::infinity();
    if (!c.one(hc.inputs, out)) {
      ++a.refused;
    } else if (!std::all_of(out.begin(), out.end(), [](double x) { return std::isfinite(x); })) {
      ++a.nonfinite;
    } else {
      for (const auto& ref : hc.accepted) {
        long double e = 0;
        for (std::size_t k = 0; k < ref.size(); ++k) {
          e = std::max(e, std::fabs(static_cast<long double>(out[k]) - ref[k]));
        }
        err = std::min(err, e);
      }
      if (task == "m2rv") {
        const double angle = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        a.max_angle_minus_pi = std::max(a.max_angle_minus_pi, angle - PI);
      }
    }
    if (a.worst_case.empty() || err > a.max_error) {
      a.max_error = err;
      a.worst_case = hc.label;
    }
  }
  return a;
}

double checksum(const Call& c, std::size_t n) {
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const double x : c.output(i)) {
      s += x;
    }
  }
  return s;
}

TaskResult measure(const std::string& task, std::size_t n, int repeats, const Call& rm,
                   const Call& eigen, const std::function<long()>& floor,
                   const std::vector<HardCase>& cases) {
  TaskResult r;
  r.name = task;
  r.rm_call = rm.call;
  r.eigen_call = eigen.call;
  // one untimed pass of each: the outputs' pages are touched, and compared
  rm.loop();
  eigen.loop();
  floor();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = distance(task, rm.output(i), eigen.output(i));
    if (!(d <= AGREEMENT)) {
      std::ostringstream why;
      why << task << ": rigidmotion and Eigen disagree on item " << i << " by " << d;
      throw std::runtime_error(why.str());
    }
    r.max_difference = std::max(r.max_difference, d);
  }
  for (int k = 0; k < repeats; ++k) {
    long refused = 0;
    // the order alternates, so that neither library always follows the other
    if (k % 2 == 0) {
      r.rm.ns_per_item.push_back(time_loop(rm.loop, n, refused));
      r.rm.refused = refused;
      r.eigen.ns_per_item.push_back(time_loop(eigen.loop, n, refused));
    } else {
      r.eigen.ns_per_item.push_back(time_loop(eigen.loop, n, refused));
      r.rm.ns_per_item.push_back(time_loop(rm.loop, n, refused));
      r.rm.refused = refused;
    }
    r.floor.ns_per_item.push_back(time_loop(floor, n, refused));
  }
  r.rm.checksum = checksum(rm, n);
  r.eigen.checksum = checksum(eigen, n);
  r.rm_hard = hard_accuracy(task, rm, cases);
  r.eigen_hard = hard_accuracy(task, eigen, cases);
  return r;
}

// The floor of a task: each output item set to the sum of the item's inputs.
template <typename Out, typename... In>
std::function<long()> floor_loop(std::vector<Out>& out, const std::vector<In>&... in) {
  return [&out, &in...]() {
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].setConstant((in[i].sum() + ...));
    }
    return 0L;
  };
}

template <typename T>
std::function<Values(std::size_t)> output_of(const std::vector<T>& out) {
  return [&out](std::size_t i) { return values(out[i]); };
}

TaskResult run_task(const std::string& task, std::size_t n, int repeats,
                    const std::vector<HardCase>& cases) {
  std::mt19937_64 rng(SEED);
  const std::vector<V4> q = random_quaternions(rng, n);
  if (task == "q2m") {
    const std::vector<Q> qe = as_eigen(q);
    std::vector<M3> R(n), Re(n), Rf(n);
    const Call rm{"rigidmotion::generated::rotation_matrix_from_quat(q, R)",
                  [&] {
                    long refused = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                      refused += !g::rotation_matrix_from_quat(q[i], R[i]);
                    }
                    return refused;
                  },
                  output_of(R),
                  [](const Values& x, Values& out) {
                    M3 m;
                    const bool ok = g::rotation_matrix_from_quat(quat_at(x, 0), m);
                    out = values(m);
                    return ok;
                  }};
    const Call eigen{"Eigen::Quaterniond(w, x, y, z).toRotationMatrix()",
                     [&] {
                       for (std::size_t i = 0; i < n; ++i) {
                         Re[i] = qe[i].toRotationMatrix();
                       }
                       return 0L;
                     },
                     output_of(Re),
                     [](const Values& x, Values& out) {
                       out = values(M3(eigen_quat(quat_at(x, 0)).toRotationMatrix()));
                       return true;
                     }};
    return measure(task, n, repeats, rm, eigen, floor_loop(Rf, q), cases);
  }
  if (task == "m2q") {
    const std::vector<M3> R = matrices(q);
    std::vector<V4> out(n), floor_out(n);
    std::vector<Q> oute(n);
    const Call rm{"rigidmotion::generated::quat_from_rotation_matrix(R, q)",
                  [&] {
                    long refused = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                      refused += !g::quat_from_rotation_matrix(R[i], out[i]);
                    }
                    return refused;
                  },
                  output_of(out),
                  [](const Values& x, Values& o) {
                    V4 p;
                    const bool ok = g::quat_from_rotation_matrix(matrix_at(x), p);
                    o = values(p);
                    return ok;
                  }};
    const Call eigen{"Eigen::Quaterniond(R) (R an Eigen::Matrix3d)",
                     [&] {
                       for (std::size_t i = 0; i < n; ++i) {
                         oute[i] = Q(R[i]);
                       }
                       return 0L;
                     },
                     output_of(oute),
                     [](const Values& x, Values& o) {
                       o = values(Q(matrix_at(x)));
                       return true;
                     }};
    return measure(task, n, repeats, rm, eigen, floor_loop(floor_out, R), cases);
  }
  if (task == "mul") {
    const std::vector<V4> p = random_quaternions(rng, n);
    const std::vector<Q> pe = as_eigen(p), qe = as_eigen(q);
    std::vector<V4> out(n), floor_out(n);
    std::vector<Q> oute(n);
    const Call rm{"rigidmotion::generated::quat_mul(p, q, pq)",
                  [&] {
                    for (std::size_t i = 0; i < n; ++i) {
                      g::quat_mul(p[i], q[i], out[i]);
                    }
                    return 0L;
                  },
                  output_of(out),
                  [](const Values& x, Values& o) {
                    V4 pq;
                    g::quat_mul(quat_at(x, 0), quat_at(x, 4), pq);
                    o = values(pq);
                    return true;
                  }};
    const Call eigen{"Eigen::Quaterniond p * q",
                     [&] {
                       for (std::size_t i = 0; i < n; ++i) {
                         oute[i] = pe[i] * qe[i];
                       }
                       return 0L;
                     },
                     output_of(oute),
                     [](const Values& x, Values& o) {
                       o = values(Q(eigen_quat(quat_at(x, 0)) * eigen_quat(quat_at(x, 4))));
                       return true;
                     }};
    return measure(task, n, repeats, rm, eigen, floor_loop(floor_out, p, q), cases);
  }
  if (task == "rv2m") {
    const std::vector<V3> r = rotvecs(q);
    std::vector<M3> R(n), Re(n), Rf(n);
    const Call rm{"rigidmotion::generated::rotation_matrix_from_rotvec(r, R)",
                  [&] {
                    long refused = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                      refused += !g::rotation_matrix_from_rotvec(r[i], R[i]);
                    }
                    return refused;
                  },
                  output_of(R),
                  [](const Values& x, Values& o) {
                    M3 m;
                    const bool ok = g::rotation_matrix_from_rotvec(vector_at(x, 0), m);
                    o = values(m);
                    return ok;
                  }};
    const Call eigen{"Eigen::AngleAxisd(r.norm(), r / r.norm()).toRotationMatrix() (identity at 0)",
                     [&] {
                       for (std::size_t i = 0; i < n; ++i) {
                         Re[i] = eigen_rv2m(r[i]);
                       }
                       return 0L;
                     },
                     output_of(Re),
                     [](const Values& x, Values& o) {
                       o = values(eigen_rv2m(vector_at(x, 0)));
                       return true;
                     }};
    return measure(task, n, repeats, rm, eigen, floor_loop(Rf, r), cases);
  }
  if (task == "m2rv") {
    const std::vector<M3> R = matrices(q);
    std::vector<V3> out(n), oute(n), floor_out(n);
    const Call rm{"rigidmotion::generated::rotvec_from_rotation_matrix(R, r)",
                  [&] {
                    long refused = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                      refused += !g::rotvec_from_rotation_matrix(R[i], out[i]);
                    }
                    return refused;
                  },
                  output_of(out),
                  [](const Values& x, Values& o) {
                    V3 v;
                    const bool ok = g::rotvec_from_rotation_matrix(matrix_at(x), v);
                    o = values(v);
                    return ok;
                  }};
    const Call eigen{"Eigen::AngleAxisd a(R); a.angle() * a.axis()",
                     [&] {
                       for (std::size_t i = 0; i < n; ++i) {
                         oute[i] = eigen_m2rv(R[i]);
                       }
                       return 0L;
                     },
                     output_of(oute),
                     [](const Values& x, Values& o) {
                       o = values(eigen_m2rv(matrix_at(x)));
                       return true;
                     }};
    return measure(task, n, repeats, rm, eigen, floor_loop(floor_out, R), cases);
  }
  if (task == "rotate") {
    const std::vector<V3> v = random_vectors(rng, n);
    const std::vector<Q> qe = as_eigen(q);
    std::vector<V3> out(n), oute(n), floor_out(n);
    const Call rm{"rigidmotion::generated::quat_rotate(q, v, out)",
                  [&] {
                    long refused = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                      refused += !g::quat_rotate(q[i], v[i], out[i]);
                    }
                    return refused;
                  },
                  output_of(out),
                  [](const Values& x, Values& o) {
                    V3 w;
                    const bool ok = g::quat_rotate(quat_at(x, 0), vector_at(x, 4), w);
                    o = values(w);
                    return ok;
                  }};
    const Call eigen{"Eigen::Quaterniond q * v (q._transformVector(v))",
                     [&] {
                       for (std::size_t i = 0; i < n; ++i) {
                         oute[i] = qe[i] * v[i];
                       }
                       return 0L;
                     },
                     output_of(oute),
                     [](const Values& x, Values& o) {
                       o = values(V3(eigen_quat(quat_at(x, 0)) * vector_at(x, 4)));
                       return true;
                     }};
    return measure(task, n, repeats, rm, eigen, floor_loop(floor_out, q, v), cases);
  }
  throw std::runtime_error("unknown task " + task);
}

// -- the machine, and the file --------------------------------------------------------------

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        return line.substr(line.find_first_not_of(" \t", colon + 1));
      }
    }
  }
  return "unknown";
}

std::vector<double> load_average() {
  std::ifstream in("/proc/loadavg");
  std::vector<double> out(3, -1.0);
  in >> out[0] >> out[1] >> out[2];
  return out;
}

std::string compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("g++ ") + __VERSION__;
#else
  return "unknown";
#endif
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out + "\"";
}

std::string number(long double x) {
  if (!std::isfinite(x)) {
    return "null";
  }
  char text[40];
  std::snprintf(text, sizeof text, "%.6Lg", x);
  return text;
}

std::string numbers_json(const std::vector<double>& xs) {
  std::string out = "[";
  for (std::size_t k = 0; k < xs.size(); ++k) {
    out += (k ? ", " : "") + number(xs[k]);
  }
  return out + "]";
}

std::string timing_json(const Timing& t, const std::string& call, const std::string& indent) {
  std::ostringstream o;
  o << "{\n";
  if (!call.empty()) {
    o << indent << "  \"call\": " << quoted(call) << ",\n";
  }
  o << indent << "  \"ns_per_item\": " << number(t.best()) << ",\n"
    << indent << "  \"median_ns_per_item\": " << number(t.median()) << ",\n"
    << indent << "  \"samples_ns_per_item\": " << numbers_json(t.ns_per_item);
  if (!call.empty()) {
    char sum[40];
    std::snprintf(sum, sizeof sum, "%.17g", t.checksum);
    o << ",\n" << indent << "  \"refused\": " << t.refused << ",\n"
      << indent << "  \"checksum\": " << sum;
  }
  o << "\n" << indent << "}";
  return o.str();
}

std::string accuracy_json(const std::string& task, const Accuracy& a, const std::string& indent) {
  std::ostringstream o;
  o << "{\"n\": " << a.n << ", \"max_error\": " << number(a.max_error)
    << ", \"worst_case\": " << quoted(a.worst_case) << ",\n"
    << indent << " \"nonfinite_items\": " << a.nonfinite << ", \"refused\": " << a.refused;
  if (task == "m2rv") {
    o << ", \"max_angle_minus_pi\": " << number(a.max_angle_minus_pi) << ", \"minimal\": "
      << (a.max_angle_minus_pi <= PI * 4 * std::numeric_limits<double>::epsilon() ? "true"
                                                                                     : "false");
  }
  return o.str() + "}";
}

void write_json(const std::string& path, const std::vector<TaskResult>& results, std::size_t n,
                int repeats, const std::string& date, double seconds,
                const std::vector<double>& load_start, const std::vector<double>& load_end) {
  std::ostringstream o;
  o << "{\n"
    << "  \"schema\": 1,\n"
    << "  \"date_utc\": " << quoted(date) << ",\n"
    << "  \"duration_s\": " << number(seconds) << ",\n"
    << "  \"machine\": {\"cpu_model\": " << quoted(cpu_model())
    << ", \"logical_cpus\": " << std::thread::hardware_concurrency() << ",\n"
    << "              \"load_average_at_start\": " << numbers_json(load_start)
    << ", \"load_average_at_end\": " << numbers_json(load_end) << "},\n"
    << "  \"compiler\": {\"version\": " << quoted(compiler())
    << ", \"flags\": " << quoted(RMBENCH_FLAGS) << "},\n"
    << "  \"eigen\": {\"version\": \"" << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "."
    << EIGEN_MINOR_VERSION << "\", \"simd\": " << quoted(Eigen::SimdInstructionSetsInUse())
    << "},\n"
    << "  \"settings\": {\"n\": " << n << ", \"repeats\": " << repeats << ", \"seed\": " << SEED
    << ", \"time\": \"best of the repeats\", \"agreement_tolerance\": " << number(AGREEMENT)
    << "},\n"
    << "  \"tasks\": {\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const TaskResult& r = results[k];
    const std::string in = "      ";
    o << "    " << quoted(r.name) << ": {\n"
      << in << "\"rigidmotion\": " << timing_json(r.rm, r.rm_call, in) << ",\n"
      << in << "\"eigen\": " << timing_json(r.eigen, r.eigen_call, in) << ",\n"
      << in << "\"floor\": " << timing_json(r.floor, "", in) << ",\n"
      << in << "\"eigen_over_rigidmotion\": " << number(r.eigen.best() / r.rm.best()) << ",\n"
      << in << "\"max_difference\": " << number(r.max_difference) << ",\n"
      << in << "\"hard\": {\n"
      << in << "  \"rigidmotion\": " << accuracy_json(r.name, r.rm_hard, in + "  ") << ",\n"
      << in << "  \"eigen\": " << accuracy_json(r.name, r.eigen_hard, in + "  ") << "\n"
      << in << "}\n"
      << "    }" << (k + 1 < results.size() ? "," : "") << "\n";
  }
  o << "  }\n}\n";
  std::ofstream out(path);
  out << o.str();
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
}

int usage() {
  std::cerr << "usage: bench --cases hard_cases.tsv --output results-cpp.json "
               "[--n 1000000] [--repeats 15]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string cases_path, output;
  std::size_t n = 1000000;
  int repeats = 15;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string key = argv[k], value = argv[k + 1];
    if (key == "--cases") {
      cases_path = value;
    } else if (key == "--output") {
      output = value;
    } else if (key == "--n") {
      n = std::stoul(value);
    } else if (key == "--repeats") {
      repeats = std::stoi(value);
    } else {
      return usage();
    }
  }
  if (argc % 2 == 0 || cases_path.empty() || output.empty() || n == 0 || repeats < 1) {
    return usage();
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const std::string date = now_utc();
    const std::vector<double> load_start = load_average();
    const auto hard = read_hard_cases(cases_path);
    std::vector<TaskResult> results;
    for (const std::string task : TASKS) {
      const auto found = hard.find(task);
      if (found == hard.end()) {
        throw std::runtime_error("no hard cases of " + task + " in " + cases_path);
      }
      results.push_back(run_task(task, n, repeats, found->second));
      const TaskResult& r = results.back();
      std::printf("%-7s rigidmotion %6.2f ns, Eigen %6.2f ns, floor %6.2f ns per item "
                  "(Eigen / rigidmotion %.2f); hard cases: max error %.2Lg and %.2Lg\n",
                  task.c_str(), r.rm.best(), r.eigen.best(), r.floor.best(),
                  r.eigen.best() / r.rm.best(), r.rm_hard.max_error, r.eigen_hard.max_error);
      std::fflush(stdout);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_json(output, results, n, repeats, date, seconds, load_start, load_average());
  } catch (const std::exception& e) {
    std::cerr << "bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
