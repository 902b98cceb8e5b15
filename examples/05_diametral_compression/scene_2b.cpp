// examples/05_diametral_compression: packing and solve in 2D on parallel bonds (--law bpm), its own translation unit.
#include "scene.hpp"

template std::unique_ptr<job::bpm_test<2>> job::pack<job::bpm_test<2>>(const args&, bd::presets::build_report<double>&);
template job::bd::diametral_compression_result job::solve(job::bpm_test<2>&, const std::string&);
