// Built with -march=native: see unit.hpp.
#define BEAMDEM_ODR_UNIT run_native
#include "unit.hpp"
