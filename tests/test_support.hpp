// Shared helpers for the tests: type lists and a size scale for sanitizer builds.
#pragma once

#include <cstdlib>
#include <cstring>

namespace beamdem::test {

/// 1 in optimised builds; smaller under the sanitizer preset (BEAMDEM_TEST_SCALE=sanitizer)
/// so the slow instrumented build still runs every test, on fewer particles or steps.
inline double scale() {
  const char* s = std::getenv("BEAMDEM_TEST_SCALE");
  return (s && std::strcmp(s, "sanitizer") == 0) ? 0.05 : 1.0;
}

/// Relative tolerance of a scalar type for "exact to round-off" assertions.
template <class S>
constexpr double tight() {
  return sizeof(S) == 4 ? 1e-3 : 1e-8;
}

}  // namespace beamdem::test

// (D, S) for Catch2 TEMPLATE_TEST_CASE_SIG: the four spaces; under the sanitizer preset
// (BEAMDEM_TEST_PAIRWISE_SPACES) two of them, which still run every dimension and every
// scalar type's code once, (2, float) and (3, double), at half the instrumented compile.
#if defined(BEAMDEM_TEST_PAIRWISE_SPACES)
#define BEAMDEM_ALL_SPACES ((int D, typename S), D, S), (2, float), (3, double)
#else
#define BEAMDEM_ALL_SPACES ((int D, typename S), D, S), (2, float), (2, double), (3, float), (3, double)
#endif

// (D, S, law tag) for the tests run over both bond laws (beam_fixtures.hpp: test::beam_law,
// test::bpm_law); pairwise under the sanitizer preset as above.
#if defined(BEAMDEM_TEST_PAIRWISE_SPACES)
#define BEAMDEM_ALL_SPACES_AND_LAWS \
  ((int D, typename S, typename Lw), D, S, Lw), (2, float, test::beam_law), (3, double, test::beam_law), \
      (2, float, test::bpm_law), (3, double, test::bpm_law)
#else
#define BEAMDEM_ALL_SPACES_AND_LAWS                                                                            \
  ((int D, typename S, typename Lw), D, S, Lw), (2, float, test::beam_law), (2, double, test::beam_law),      \
      (3, float, test::beam_law), (3, double, test::beam_law), (2, float, test::bpm_law),                     \
      (2, double, test::bpm_law), (3, float, test::bpm_law), (3, double, test::bpm_law)
#endif
// (D, law tag): double only, for the frame tests
#define BEAMDEM_DIMS_AND_LAWS \
  ((int D, typename Lw), D, Lw), (2, test::beam_law), (3, test::beam_law), (2, test::bpm_law), (3, test::bpm_law)
