#include "db/station_witness.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "core/io/app_paths.h"
#include "db/audit_witness.h"
#include "db/database_location.h"
#include "db/statement.h"
#include "db/station_name.h"
#include "db/utc_time.h"

namespace exo::db {

std::optional<std::string> stationWitnessPath(Connection& c) {
    if (!c.isServer()) return std::nullopt;
    Statement st = c.prepare("SELECT current_database()");
    st.step();
    const std::string name = fmt::format("{}_{}_{}", c.clientOption("host").value_or("localhost"),
                                         c.clientOption("port").value_or("5432"), st.getText(0));
    return appDataDir() + "/audit-heads/" + fileNamePart(name) + ".txt";
}

std::string keepStationWitness(Connection& c) {
    try {
        const auto path = stationWitnessPath(c);
        if (!path) return {};
        const std::string line = fmt::format("{} {} {}\n", isoUtc(std::chrono::system_clock::now()),
                                             stationName(), audit::headLine(audit::currentHead(c)));
        std::filesystem::create_directories(std::filesystem::path(*path).parent_path());
        const std::string temp = *path + ".new";
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
        if (fd < 0) return fmt::format("{}: {}", temp, std::strerror(errno));
        const bool written =
            ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size()) &&
            ::fsync(fd) == 0;
        ::close(fd);
        if (!written || std::rename(temp.c_str(), path->c_str()) != 0) {
            return fmt::format("{}: {}", *path, std::strerror(errno));
        }
        return {};
    } catch (const std::exception& e) {
        return e.what();
    }
}

}  // namespace exo::db
