// Composite 8-point Gauss-Legendre for the analytic tests: an independent check of the
// library's own adaptive quadrature.
#pragma once

namespace beamdem::test {

/// Integral of f over [a, b] with n panels of 8-point Gauss-Legendre.
template <class F>
double gauss_legendre(const F& f, double a, double b, int n) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double sum = 0;
  const double h = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    const double m = a + (i + 0.5) * h;
    for (int k = 0; k < 4; ++k) sum += w[k] * (f(m - 0.5 * h * x[k]) + f(m + 0.5 * h * x[k]));
  }
  return 0.5 * h * sum;
}

}  // namespace beamdem::test
