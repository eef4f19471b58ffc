#include "services/session/resource_paths.h"

#include <system_error>

namespace exo::services {
namespace {

namespace fs = std::filesystem;

// How far above the executable's folder the build tree's copy may be: tests/ui/app/x is three
// folders below <build>.
constexpr int kBuildTreeDepth = 4;

bool isDir(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
}

}  // namespace

fs::path resourceDirFor(const fs::path& exe) {
    fs::path dir = exe.parent_path();
    if (dir.empty()) return {};
    const fs::path installed = dir.parent_path() / "share" / "exorehab";
    if (isDir(installed)) return installed;
    // Only a folder the build marked: an unmarked share/exorehab further up belongs to
    // another installation (/usr/local/bin/x must not take /usr/share/exorehab).
    for (int up = 0; up < kBuildTreeDepth && dir.has_relative_path(); ++up) {
        dir = dir.parent_path();
        const fs::path candidate = dir / "share" / "exorehab";
        std::error_code ec;
        if (fs::exists(candidate / kBuildTreeMarker, ec)) return candidate;
    }
    return {};
}

const fs::path& resourceDir() {
    static const fs::path dir = [] {
        std::error_code ec;
        const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        return ec ? fs::path() : resourceDirFor(exe);
    }();
    return dir;
}

fs::path resourceFile(const std::string& relative) {
    const fs::path& dir = resourceDir();
    return dir.empty() ? fs::path() : dir / relative;
}

}  // namespace exo::services
