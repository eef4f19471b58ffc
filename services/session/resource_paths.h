#pragma once
// Where the application's shipped resources are (default configs, exercises), found at run
// time from the running executable, never from a path fixed at compile time:
//   <exe dir>/../share/exorehab               an installed tree, whatever its prefix
//   <build>/share/exorehab (marked .build-tree)  the copy the build makes, for executables
//                                              anywhere below <build> (app/cli, tests/...)
#include <filesystem>
#include <string>

namespace exo::services {

// The file the build tree's copy is marked with; an installed tree has none.
inline constexpr const char* kBuildTreeMarker = ".build-tree";

// The resource folder for an executable at `exe`; empty when there is none.
std::filesystem::path resourceDirFor(const std::filesystem::path& exe);
// resourceDirFor(/proc/self/exe), looked up once.
const std::filesystem::path& resourceDir();
// resourceDir() / relative (e.g. "config/default.yaml"); empty when there is no resource folder.
std::filesystem::path resourceFile(const std::string& relative);

}  // namespace exo::services
