// Built with -march=x86-64 (SSE2): see unit.hpp.
#define BEAMDEM_ODR_UNIT run_portable
#include "unit.hpp"
