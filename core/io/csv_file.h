#pragma once
// A buffered text file for CSV output that reports every failure (disk full, removed
// directory) as an exception naming the file, instead of silently truncating.
#include <cstdio>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace exo {

class CsvFile {
  public:
    explicit CsvFile(const std::string& path);
    ~CsvFile();
    CsvFile(const CsvFile&) = delete;
    CsvFile& operator=(const CsvFile&) = delete;

    fmt::memory_buffer& buffer() { return buffer_; }
    // Writes the buffer out when it is large; call after each row.
    void rowDone();
    // Flushes and closes; throws std::runtime_error on any write error.
    void close();
    const std::string& path() const { return path_; }

  private:
    void flushBuffer();

    std::string path_;
    std::FILE* file_ = nullptr;
    fmt::memory_buffer buffer_;
};

}  // namespace exo
