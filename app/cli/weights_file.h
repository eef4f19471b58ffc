#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace exo::cli {

std::vector<std::uint8_t> readBinaryFile(const std::string& path);
// Writes to a temporary file then renames it, so a failed write never leaves half a file.
void writeBinaryFile(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace exo::cli
