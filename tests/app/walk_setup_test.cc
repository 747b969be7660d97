// The shipped demo file is the built-in demo (the file documents every key with its default).

#include "app/walk_setup.h"
#include "common/data_dir.h"

#include <gtest/gtest.h>

namespace lipwalk::app {
namespace {

TEST(WalkSetupTest, TheShippedDemoFileIsTheBuiltInDemo) {
  const config::WalkConfig from_file =
      config::LoadWalkConfig((DataDir() / "configs" / "demo.yaml").string());
  EXPECT_TRUE(from_file == config::DemoConfig());
}

}  // namespace
}  // namespace lipwalk::app
