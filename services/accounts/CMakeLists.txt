# Local accounts and roles (Qt-free): the CLI and the GUI share them. Argon2id through
# libsodium (Debian libsodium-dev, libsodium.pc).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
add_library(exorehab_accounts STATIC
  role.cpp
  permission_denied.cpp
  account_problem.cpp
  password_policy.cpp
  password_hash.cpp
  account_service.cpp
)
target_include_directories(exorehab_accounts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_accounts
  PUBLIC exorehab_db
  PRIVATE PkgConfig::SODIUM fmt::fmt nlohmann_json::nlohmann_json exorehab_warnings)
