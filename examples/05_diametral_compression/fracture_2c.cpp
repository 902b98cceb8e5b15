// examples/05_diametral_compression: the run to failure in 2D with contacts, its own translation unit.
#include "fracture.hpp"

template void job::fracture_contacts<2>(const args&, const bd::diametral_compression<bd::space<2, double>>&, bd::io::json_object&, const snapshot_inputs&);
