// Catch2 main for every test executable. With BEAMDEM_FPE_TRAPS (the debug preset) a
// floating-point invalid operation, division by zero or overflow stops the test at the
// faulting instruction instead of propagating a silent NaN (as libigl's tests/main.cpp).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
#include <fenv.h>
#endif

int main(int argc, char* argv[]) {
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
#endif
  return Catch::Session().run(argc, argv);
}
