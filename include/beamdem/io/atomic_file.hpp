// beamdem/io/atomic_file.hpp: writes a whole file under a temporary name in the same
// folder, then renames it over the target, so a reader (or a run killed half-way) sees
// either the previous complete file or the new complete file, never a partial one.
// rename() within one folder is atomic on POSIX file systems.
#pragma once

#include <beamdem/core/error.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace beamdem::io {

/// The temporary name used while `path` is being written: `path` + ".tmp" (same folder,
/// so the final rename never crosses a file system).
inline std::string temporary_name(const std::string& path) { return path + ".tmp"; }

/// Writes `bytes` to `path` atomically. `who` names the caller in error messages; every
/// error names the path. On failure the temporary file is removed and `path` is untouched.
inline void write_file_atomically(const std::string& path, std::string_view bytes, const char* who) {
  if (path.empty()) beamdem::detail::fail(who, ": the output path is empty");
  const std::string tmp = temporary_name(path);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) beamdem::detail::fail(who, ": cannot open '", tmp, "' for writing (for '", path, "')");
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.close();
    if (!f) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      beamdem::detail::fail(who, ": writing '", tmp, "' failed (for '", path, "')");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    beamdem::detail::fail(who, ": cannot rename '", tmp, "' to '", path, "': ", ec.message());
  }
}

}  // namespace beamdem::io
