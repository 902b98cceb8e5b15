#include <beamdem/packing/sizes.hpp>

#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"

using namespace beamdem;

namespace {
template <class S>
void sample_stats(const std::vector<S>& r, double& mean, double& cv) {
  double m = 0, v = 0;
  for (auto x : r) m += x;
  m /= double(r.size());
  for (auto x : r) v += (x - m) * (x - m);
  mean = m;
  cv = std::sqrt(v / double(r.size())) / m;
}
}  // namespace

TEMPLATE_TEST_CASE("radius_distribution hits the requested mean and CV", "[sizes]", float, double) {
  for (const double cv : {0.0, 0.1, 0.3, 0.5}) {
    const radius_distribution<TestType> dist(TestType(1e-4), TestType(cv));
    // exact moments of the truncated law
    CHECK(dist.moment(1) == Approx(double(TestType(1e-4))).epsilon(1e-10));
    const double cv_exact = std::sqrt(std::max(0.0, dist.moment(2) / (dist.moment(1) * dist.moment(1)) - 1));
    CHECK(cv_exact == Approx(cv).margin(1e-9));
    const auto r = dist.draw(200000, 7);
    double m, c;
    sample_stats(r, m, c);
    CHECK(m == Approx(1e-4).epsilon(0.01));
    CHECK(c == Approx(cv).margin(0.01));
    for (auto x : r) {
      REQUIRE(x >= dist.min_radius() * TestType(1 - 1e-6));
      REQUIRE(x <= dist.max_radius() * TestType(1 + 1e-6));
    }
  }
}

TEST_CASE("radius_distribution is reproducible from the seed", "[sizes]") {
  const radius_distribution<double> dist(1.0, 0.3);
  CHECK(dist.draw(1000, 5) == dist.draw(1000, 5));
  CHECK(dist.draw(1000, 5) != dist.draw(1000, 6));
  CHECK(dist.max_radius() / dist.min_radius() == Approx(std::exp(5 * dist.sigma())));
}

TEST_CASE("radius_distribution rejects bad parameters", "[sizes]") {
  CHECK_THROWS_AS(radius_distribution<double>(0.0, 0.3), error);
  CHECK_THROWS_AS(radius_distribution<double>(1.0, -0.1), error);
  CHECK_THROWS_AS(radius_distribution<double>(1.0, 1.5), error);
  CHECK_THROWS_AS(radius_distribution<double>(1.0, 0.3, 0.1), error);
}

TEST_CASE("normal quantile inverts the normal CDF", "[sizes]") {
  for (double p : {1e-10, 1e-4, 0.01, 0.3, 0.5, 0.77, 0.99, 1 - 1e-7})
    CHECK(detail::normal_cdf(detail::normal_quantile(p)) == Approx(p).epsilon(1e-12));
}
