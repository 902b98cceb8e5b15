// examples/05_diametral_compression: packing and solve in 2D, double, on beams, its own translation unit.
#include "scene.hpp"

template std::unique_ptr<job::beam_test<2, double>> job::pack<job::beam_test<2, double>>(const args&, bd::presets::build_report<double>&);
template job::bd::diametral_compression_result job::solve(job::beam_test<2, double>&, const std::string&);
