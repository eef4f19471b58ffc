#include "core/io/app_paths.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace exo {

std::string appDataDir() {
    namespace fs = std::filesystem;
    fs::path base;
    if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg != nullptr && *xdg != '\0') {
        base = xdg;
    } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        base = fs::path(home) / ".local" / "share";
    } else {
        throw std::runtime_error(
            "neither XDG_DATA_HOME nor HOME is set: no application-data folder");
    }
    const fs::path dir = base / "exorehab";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        throw std::runtime_error(fmt::format("cannot create the application-data folder '{}': {}",
                                             dir.string(), ec.message()));
    }
    // It holds health data: the owner only, whatever the umask made of it.
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace, ec);
    if (ec) {
        throw std::runtime_error(
            fmt::format("cannot make the application-data folder '{}' private (mode 0700): {}",
                        dir.string(), ec.message()));
    }
    return dir.string();
}

}  // namespace exo
