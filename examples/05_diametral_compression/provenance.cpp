// examples/05_diametral_compression: the commit the main job was built from, its own
// translation unit: the header is regenerated at every build (cmake/git_commit.cmake) and
// changes only with the commit, which then recompiles this unit alone.
#include <beamdem_git_commit.hpp>

namespace job {
const char* git_commit() { return BEAMDEM_GIT_COMMIT; }
}  // namespace job
