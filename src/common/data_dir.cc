#include "common/data_dir.h"

#include <cstdlib>
#include <system_error>

namespace lipwalk {
namespace {

std::filesystem::path FindDataDir() {
  namespace fs = std::filesystem;
  if (const char* from_env = std::getenv("LIPWALK_DATA_DIR"); from_env && *from_env) {
    return fs::path(from_env);
  }
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = executable.parent_path().parent_path() / "share" / "lipwalk";
    if (fs::is_directory(installed / "models", error)) return installed;
  }
  return fs::path(LIPWALK_SOURCE_DIR);  // compiled into this file only (CMakeLists.txt)
}

}  // namespace

const std::filesystem::path& DataDir() {
  static const std::filesystem::path data_dir = FindDataDir();
  return data_dir;
}

}  // namespace lipwalk
