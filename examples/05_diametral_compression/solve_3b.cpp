// examples/05_diametral_compression: the quasi-static solve in 3D on parallel bonds (--law bpm), its own translation unit.
#include "scene.hpp"

template job::bd::diametral_compression_result job::solve(job::bpm_test<3>&, const std::string&);
