// What the installed target gives every unit of a consumer (issue #33): OpenMP exactly
// when the consumer asked for the component openmp (beamdem::beamdem alone adds no
// -fopenmp), and the configured SIMD batch width, one value for all its units.
#if BEAMDEM_CONSUMER_OPENMP && !defined(_OPENMP)
#error "beamdem::openmp did not compile this consumer with OpenMP"
#elif !BEAMDEM_CONSUMER_OPENMP && defined(_OPENMP)
#error "beamdem::beamdem compiled this consumer with OpenMP; only the component openmp may"
#endif
#ifndef BEAMDEM_SIMD_BYTES
#error "beamdem::beamdem did not define BEAMDEM_SIMD_BYTES (the exported INTERFACE definition)"
#endif
