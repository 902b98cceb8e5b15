// examples/04_calibration: the virtual tests in 3D, elastic and strength, their own translation unit.
#include "virtual_tests_def.hpp"

template calib::measured calib::measure<3>(const cal::sample<3>&, double, double, int, double);
template calib::cal::strength_result calib::tension_peak<3>(const cal::sample<3>&, double, double,
                                                            const std::vector<double>&, const cal::strength_options&);
