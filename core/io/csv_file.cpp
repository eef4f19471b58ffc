#include "core/io/csv_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace exo {

CsvFile::CsvFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
    if (file_ == nullptr) {
        throw std::runtime_error(
            fmt::format("cannot open '{}' for writing: {}", path, std::strerror(errno)));
    }
}

CsvFile::~CsvFile() {
    if (file_ != nullptr) std::fclose(file_);
}

void CsvFile::flushBuffer() {
    if (buffer_.size() == 0) return;
    if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
        throw std::runtime_error(
            fmt::format("writing '{}' failed: {}", path_, std::strerror(errno)));
    }
    buffer_.clear();
}

void CsvFile::rowDone() {
    if (buffer_.size() > (1u << 16)) flushBuffer();
}

void CsvFile::close() {
    if (file_ == nullptr) return;
    flushBuffer();
    const bool failed = std::fflush(file_) != 0 || std::ferror(file_) != 0;
    const int error = errno;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (failed || close_failed) {
        throw std::runtime_error(
            fmt::format("writing '{}' failed: {}", path_, std::strerror(error)));
    }
}

}  // namespace exo
