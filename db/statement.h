#pragma once
// A prepared SQLite statement (RAII over sqlite3_stmt). Parameters are 1-based,
// columns 0-based, as in the C API.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3_stmt;

namespace exo::db {

class Connection;

class Statement {
  public:
    Statement(const Connection& connection, sqlite3_stmt* stmt) noexcept
        : connection_(&connection), stmt_(stmt) {}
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
    void check(int rc, const char* what) const;

    const Connection* connection_;
    sqlite3_stmt* stmt_;
};

}  // namespace exo::db
