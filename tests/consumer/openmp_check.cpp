// The consumer is compiled with OpenMP exactly when it asked for the component openmp:
// beamdem::beamdem alone adds no -fopenmp, beamdem::openmp adds it.
#if BEAMDEM_CONSUMER_OPENMP && !defined(_OPENMP)
#error "beamdem::openmp did not compile this consumer with OpenMP"
#elif !BEAMDEM_CONSUMER_OPENMP && defined(_OPENMP)
#error "beamdem::beamdem compiled this consumer with OpenMP; only the component openmp may"
#endif
