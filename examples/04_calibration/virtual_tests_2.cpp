// examples/04_calibration: the virtual tests in 2D, elastic and strength, their own translation unit.
#include "virtual_tests_def.hpp"

template calib::measured calib::measure<2>(const cal::sample<2>&, double, double, int, double);
template calib::cal::strength_result calib::tension_peak<2>(const cal::sample<2>&, double, double,
                                                            const std::vector<double>&, const cal::strength_options&);
