#pragma once
// What every ui/app test needs: a fresh HOME, XDG_DATA_HOME and XDG_CONFIG_HOME (so
// QSettings and the default database are the test's own), a real database file in it,
// and the real main window over it, logged in as an administrator (or, on request, on a
// database without an account and nobody logged in).
#include <array>
#include <memory>
#include <string>

#include <QTemporaryDir>
#include <QUndoStack>
#include <QWidget>

#include "core/model/plant_params.h"
#include "db/database.h"
#include "services/accounts/account_service.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/app_context.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/window/main_window.h"

namespace exo::ui::test {

// The test accounts' passwords (hashed at libsodium's minimum cost).
inline const char* const kAdminName = "admin";
inline const char* const kAdminPassword = "admin-password-1";
inline const char* const kTherapistPassword = "therapist-password-1";

class UiAppFixture {
  public:
    enum class Start {
        LoggedInAdmin,  // an administrator account exists and is logged in: the window opens
        NoAccount,      // an empty database, nobody logged in, no window (first start)
    };
    // call from init(); `location`: a database server's URI (empty: the default file)
    void setUp(Start start = Start::LoggedInAdmin, const std::string& location = {});
    void tearDown();  // call from cleanup()

    MainWindow& window() { return *window_; }
    bool hasWindow() const { return window_ != nullptr; }
    CurrentUser& user() { return *user_; }
    // A therapist account (added by the administrator); returns who they are.
    accounts::Actor addTherapist(const std::string& user_name, const std::string& display_name);
    // Logs `user_name` in through the service, as the login dialog does.
    void logIn(const std::string& user_name, const std::string& password);
    db::Database& database() { return *database_; }
    DatabaseWorker& worker() { return *worker_; }
    QUndoStack& undo() { return *undo_; }
    // Waits (the event loop running) until the database worker has answered every request.
    void settle();
    AppContext& context() { return *context_; }
    QString dir() const { return dir_->path(); }
    // A new window over the same database and settings (after the first was closed).
    void reopenWindow();

    template <typename T>
    T* find(const QString& object_name) const {
        return window_->findChild<T*>(object_name);
    }

  private:
    accounts::AccountService service();

    std::unique_ptr<QTemporaryDir> dir_;
    std::unique_ptr<db::Database> database_;
    std::unique_ptr<DatabaseWorker> worker_;
    std::unique_ptr<QUndoStack> undo_;
    std::unique_ptr<CurrentUser> user_;
    std::unique_ptr<AppContext> context_;
    std::unique_ptr<MainWindow> window_;
};

// A config in `dir` whose timing limits no loaded machine reaches (tests of the pages, not
// of the machine's latency: the timing faults are tested in tests/core/runtime and tests/cli).
QString tolerantTimingConfig(const QString& dir);

// A subject stored through the repository: F, 1961, 64 kg, 1.65 m, elbow 0..130 degrees.
void addSubjectWithElbowRange(db::Database& database, const std::string& code);

// The preset "paper" cut to 5 s, stored as the exercise "five-seconds": a short real session.
void addFiveSecondExercise(db::Database& database, const std::array<JointLimits, kJoints>& limits);

}  // namespace exo::ui::test
