// Prints the coefficients of include/quatframe/detail/atan2.hpp's polynomials and their error.
//
//   g++ -O2 -I/usr/include/eigen3 scripts/fit_atan_polynomial.cpp -o /tmp/fit_atan
//   /tmp/fit_atan 13 0.29855   # double: P of degree 12 on s = u² ≤ tan²(0.5)·1.0003
//   /tmp/fit_atan 7 0.29855    # float (evaluated in double): P of degree 6
//
// atan u = u + u s P(s), s = u², P(s) = c0 + c1 s + … fitted by weighted least squares (relative
// error of atan u) on Chebyshev nodes of [0, S], in long double with Eigen's column-pivoting QR.
// Least squares on Chebyshev nodes is within a small factor of the minimax error; one degree more
// than the minimax needs keeps the fit's error far below the evaluation's rounding.
#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  using LD = long double;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s TERMS S   (S: the largest s = u² to fit)\n", argv[0]);
    return 2;
  }
  const int terms = std::atoi(argv[1]);
  const LD S = std::strtold(argv[2], nullptr);
  const int nodes = 4000;
  const LD pi = 3.141592653589793238462643383279502884L;
  Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic> A(nodes, terms);
  Eigen::Matrix<LD, Eigen::Dynamic, 1> b(nodes);
  for (int r = 0; r < nodes; ++r) {
    const LD s = S * (1 + std::cos(pi * (r + 0.5L) / nodes)) / 2, u = std::sqrt(s), f = std::atan(u);
    LD power = 1;
    for (int c = 0; c < terms; ++c, power *= s) A(r, c) = u * s * power / f;
    b(r) = (f - u) / f;
  }
  const Eigen::Matrix<LD, Eigen::Dynamic, 1> c = A.colPivHouseholderQr().solve(b);
  LD worst = 0;
  for (int r = 1; r < 200000; ++r) {
    const LD s = S * r / 199999, u = std::sqrt(s);
    LD p = 0;
    for (int k = terms - 1; k >= 0; --k) p = p * s + c(k);
    worst = std::fmax(worst, std::fabs((u + u * s * p - std::atan(u)) / std::atan(u)));
  }
  std::printf("// %d terms on s <= %Lg: largest relative error %Lg\n", terms, S, worst);
  for (int k = 0; k < terms; ++k) std::printf("%.21Lg\n", c(k));
}
