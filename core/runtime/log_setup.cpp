#include "core/runtime/log_setup.h"

#include <filesystem>
#include <memory>

#include <spdlog/sinks/rotating_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "core/io/app_paths.h"

namespace exo {

std::string setUpLogging(bool verbose_console) {
    const std::filesystem::path dir = std::filesystem::path(appDataDir()) / "logs";
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "exorehab.log").string();
    if (spdlog::get("exorehab")) return file;
    auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    console->set_level(verbose_console ? spdlog::level::debug : spdlog::level::warn);
    auto rotating =
        std::make_shared<spdlog::sinks::rotating_file_sink_mt>(file, 5 * 1024 * 1024, 5);
    rotating->set_level(spdlog::level::debug);
    auto logger =
        std::make_shared<spdlog::logger>("exorehab", spdlog::sinks_init_list{console, rotating});
    logger->set_level(spdlog::level::debug);
    logger->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] %v");
    spdlog::set_default_logger(logger);
    return file;
}

}  // namespace exo
