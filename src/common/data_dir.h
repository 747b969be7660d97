#pragma once
// Where lipwalk's data (models/, configs/, scripts/) lives, so that a binary finds it from any
// working directory, installed or not.

#include <filesystem>

namespace lipwalk {

// The first of: $LIPWALK_DATA_DIR; <folder of the running executable>/../share/lipwalk (an
// installed binary: `cmake --install` lays the data there); the source tree the binary was built
// from (a binary or test run from the build tree).
const std::filesystem::path& DataDir();

}  // namespace lipwalk
