#pragma once
// A prepared statement of a Connection's engine. Parameters (`?` or `?N` in the SQL) are
// 1-based, columns 0-based, as in SQLite's C API.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3_stmt;

namespace exo::db {

class Connection;
namespace engine {
class StatementEngine;
}

class Statement {
  public:
    // Takes over an SQLite statement prepared on connection's handle().
    Statement(const Connection& connection, sqlite3_stmt* stmt);
    Statement(const Connection& connection, std::unique_ptr<engine::StatementEngine> impl) noexcept;
    ~Statement();
    Statement(Statement&& other) noexcept;
    Statement& operator=(Statement&&) = delete;
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
    Statement& bind(int index, double value);
    Statement& bind(int index, std::string_view text);
    Statement& bind(int index, const char* text) { return bind(index, std::string_view(text)); }
    Statement& bind(int index, std::span<const std::uint8_t> blob);
    Statement& bindNull(int index);
    template <typename T>
    Statement& bind(int index, const std::optional<T>& value) {
        return value ? bind(index, *value) : bindNull(index);
    }

    // Runs one step: true when a row is available, false when done. Throws DbError.
    bool step();
    // Runs a statement that returns no rows.
    void run();
    void reset();

    bool isNull(int column) const;
    std::int64_t getInt(int column) const;
    double getDouble(int column) const;
    std::string getText(int column) const;
    std::optional<std::string> getOptionalText(int column) const;
    std::optional<double> getOptionalDouble(int column) const;
    std::optional<std::int64_t> getOptionalInt(int column) const;
    std::vector<std::uint8_t> getBlob(int column) const;

  private:
    const Connection* connection_;
    std::unique_ptr<engine::StatementEngine> impl_;
};

}  // namespace exo::db
