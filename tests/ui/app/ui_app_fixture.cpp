#include "ui_app_fixture.h"

#include <QFile>
#include <QSettings>
#include <QTest>

#include "db/exercise_repository.h"
#include "db/subject_repository.h"
#include "services/accounts/account_service.h"
#include "ui/app/common/units.h"

namespace exo::ui::test {

void UiAppFixture::setUp(Start start, const std::string& location) {
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
    const QByteArray root = dir_->path().toLocal8Bit();
    qputenv("HOME", root);
    qputenv("XDG_DATA_HOME", root + "/data");
    qputenv("XDG_CONFIG_HOME", root + "/config");
    // QSettings reads XDG_CONFIG_HOME once per process: point it at this test's folder.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_->path() + "/config");
    database_ =
        std::make_unique<db::Database>(location.empty() ? db::defaultDatabasePath() : location);
    worker_ = std::make_unique<DatabaseWorker>(*database_);
    undo_ = std::make_unique<QUndoStack>();
    user_ = std::make_unique<CurrentUser>();
    context_ = std::make_unique<AppContext>(AppContext{*database_, *worker_, *undo_, *user_});
    context_->password_cost = accounts::kTestCost;
    if (start == Start::NoAccount) return;
    service().createFirstAdmin(kAdminName, "Test Administrator", kAdminPassword);
    logIn(kAdminName, kAdminPassword);
    reopenWindow();
}

accounts::AccountService UiAppFixture::service() {
    return accounts::AccountService(
        database_->connection(), [] { return std::chrono::system_clock::now(); },
        accounts::kTestCost);
}

void UiAppFixture::logIn(const std::string& user_name, const std::string& password) {
    const accounts::LoginResult r = service().login(user_name, password, "gui");
    QVERIFY2(r.ok(), r.message.c_str());
    user_->signIn(*r.actor);
}

accounts::Actor UiAppFixture::addTherapist(const std::string& user_name,
                                           const std::string& display_name) {
    const accounts::LoginResult admin = service().login(kAdminName, kAdminPassword, "test");
    if (!admin.ok()) qFatal("the test administrator cannot log in: %s", admin.message.c_str());
    return service().addAccount(*admin.actor, user_name, display_name, accounts::Role::Therapist,
                                kTherapistPassword);
}

void UiAppFixture::reopenWindow() {
    window_.reset();
    window_ = std::make_unique<MainWindow>(*context_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    settle();
}

void UiAppFixture::settle() {
    // A reply may send the next request (a subject's list, then their history).
    for (int round = 0; round < 3; ++round) {
        QTRY_COMPARE_WITH_TIMEOUT(worker_->pending(), 0, 10000);
        QCoreApplication::processEvents();
    }
}

void UiAppFixture::tearDown() {
    window_.reset();
    context_.reset();
    undo_.reset();
    user_.reset();
    worker_.reset();
    database_.reset();
    dir_.reset();
}

QString tolerantTimingConfig(const QString& dir) {
    const QString path = dir + QStringLiteral("/tolerant-timing.yaml");
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    out.write(
        "safety:\n  stall_warning: 0.05\n  max_control_gap: 0.5\n"
        "  max_missed_share: 0.9\n  watchdog_timeout: 5.0\n");
    return path;
}

void addSubjectWithElbowRange(db::Database& database, const std::string& code) {
    db::Subject s;
    s.code = code;
    s.sex = 'F';
    s.birth_year = 1961;
    s.body_mass_kg = 64.0;
    s.height_m = 1.65;
    s.rom[1] = db::RangeOfMotion{0.0, toRadians(130.0)};
    db::SubjectRepository(database.connection()).add(s, PlantParams{}.limits);
}

void addFiveSecondExercise(db::Database& database, const std::array<JointLimits, kJoints>& limits) {
    db::ExerciseRepository exercises(database.connection());
    db::ExerciseRecord five = exercises.getByName("paper");
    five.id = 0;
    five.exercise.name = "five-seconds";
    five.exercise.duration = 5.0;
    five.is_preset = false;
    exercises.add(five, limits);
}

}  // namespace exo::ui::test
