// Where an executable finds the shipped resources: beside its prefix when installed, the
// build's marked copy in the build tree, and never another installation further up.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "services/session/resource_paths.h"

namespace exo {
namespace {

namespace fs = std::filesystem;

class ResourcePaths : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("exorehab-resources-" + std::to_string(::getpid()));
        fs::remove_all(root_);
    }
    void TearDown() override { fs::remove_all(root_); }
    fs::path dir(const std::string& relative) {
        fs::create_directories(root_ / relative);
        return root_ / relative;
    }
    fs::path root_;
};

TEST_F(ResourcePaths, AnInstalledExecutableTakesItsPrefixsShare) {
    const fs::path share = dir("usr/share/exorehab");
    dir("usr/bin");
    EXPECT_EQ(services::resourceDirFor(root_ / "usr/bin/exorehab-cli"), share);
    // Any prefix: /opt/exorehab/bin -> /opt/exorehab/share/exorehab.
    const fs::path opt = dir("opt/exorehab/share/exorehab");
    EXPECT_EQ(services::resourceDirFor(root_ / "opt/exorehab/bin/exorehab"), opt);
}

TEST_F(ResourcePaths, TheBuildTreeCopyIsFoundOnlyWhenMarked) {
    const fs::path share = dir("build/share/exorehab");
    dir("build/app/cli");
    dir("build/tests/ui/app");
    // Unmarked, it could be another installation: not taken.
    EXPECT_EQ(services::resourceDirFor(root_ / "build/app/cli/exorehab-cli"), fs::path());
    std::ofstream(share / services::kBuildTreeMarker) << "build tree\n";
    EXPECT_EQ(services::resourceDirFor(root_ / "build/app/cli/exorehab-cli"), share);
    EXPECT_EQ(services::resourceDirFor(root_ / "build/tests/ui/app/exorehab_ui_screenshots"),
              share);
}

TEST_F(ResourcePaths, AnotherInstallationFurtherUpIsNotTaken) {
    // /usr/local/bin/exorehab without /usr/local/share/exorehab must not take /usr/share's.
    dir("usr/share/exorehab");
    dir("usr/local/bin");
    EXPECT_EQ(services::resourceDirFor(root_ / "usr/local/bin/exorehab"), fs::path());
}

TEST(ResourcePathsOfThisTest, TheBuildTreesCopyHoldsTheDefaults) {
    // This test runs from the build tree: the build's copy of resources/ is its resource folder.
    const fs::path defaults = services::resourceFile("config/default.yaml");
    ASSERT_FALSE(defaults.empty());
    EXPECT_TRUE(fs::exists(defaults.parent_path().parent_path() / services::kBuildTreeMarker));
    EXPECT_TRUE(fs::is_regular_file(defaults)) << defaults;
    EXPECT_TRUE(fs::is_regular_file(services::resourceFile("exercises/paper.yaml")));
}

}  // namespace
}  // namespace exo
