// Live updates between stations (issue 28, item 4), on the tests' own PostgreSQL server
// (label `server`): the GUI over a server URI, a second process (exorehab-cli) adding a
// subject, the Subjects page listing it within 1 s of that process's exit; and after the
// server restarts, the listener back and the pages re-read what they show.
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QTest>

#include "db/subject_repository.h"
#include "tests/support/postgres_server.h"
#include "ui/app/common/server_changes.h"
#include "ui/app/session/session_page.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/window/translation.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

class LiveUpdatesTests : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void aSubjectAddedOnAnotherStationIsListedWithinASecond();
    void thisStationsOwnChangeRefreshesAFewTimesNotInALoop();
    void afterTheServerRestartsThePagesReadAgain();
    void theSessionPagesSubjectPickerFollowsAnotherStation();

  private:
    bool listed(const QString& code) const;
    // A subject added through a connection of its own, as another station would.
    void addSubjectElsewhere(const std::string& code);
    exo::test::PostgresServer* server_ = nullptr;
    std::string uri_;
    UiAppFixture fixture_;
};

void LiveUpdatesTests::init() {
    std::string why_not;
    server_ = exo::test::PostgresServer::shared(why_not);
    if (!server_) QSKIP(why_not.c_str());
    uri_ = server_->createDatabase();
    fixture_.setUp(UiAppFixture::Start::LoggedInAdmin, uri_);
    ServerChanges* changes = fixture_.worker().serverChanges();
    QVERIFY(changes != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(changes->listening(), 10000);
    fixture_.settle();
}

void LiveUpdatesTests::cleanup() {
    fixture_.tearDown();
    if (server_ && !server_->running()) server_->start();  // a test failed while it was down
}

void LiveUpdatesTests::addSubjectElsewhere(const std::string& code) {
    db::Database other(uri_);
    db::Subject s;
    s.code = code;
    s.sex = 'F';
    s.birth_year = 1975;
    s.body_mass_kg = 62.0;
    s.height_m = 1.65;
    db::SubjectRepository(other.connection()).add(s, fixture_.context().device_limits);
}

bool LiveUpdatesTests::listed(const QString& code) const {
    auto* table = fixture_.find<QTableView>(QStringLiteral("subjectTable"));
    const QAbstractItemModel* model = table->model();
    for (int row = 0; row < model->rowCount(); ++row) {
        if (model->index(row, 0).data().toString() == code) return true;
    }
    return false;
}

void LiveUpdatesTests::aSubjectAddedOnAnotherStationIsListedWithinASecond() {
    QVERIFY(!listed(QStringLiteral("S-OTHER")));
    QProcess other;
    other.setProgram(QStringLiteral(EXOREHAB_CLI));
    other.setArguments(
        {QStringLiteral("subject"), QStringLiteral("add"), QStringLiteral("--db"),
         QString::fromStdString(uri_), QStringLiteral("--user"), QString::fromLatin1(kAdminName),
         QStringLiteral("--password-fd"), QStringLiteral("0"), QStringLiteral("--code"),
         QStringLiteral("S-OTHER"), QStringLiteral("--sex"), QStringLiteral("F"),
         QStringLiteral("--birth-year"), QStringLiteral("1970"), QStringLiteral("--mass"),
         QStringLiteral("60"), QStringLiteral("--height"), QStringLiteral("1.6")});
    // Both moments on one clock: the page's refresh may even come before the exit is seen.
    QElapsedTimer clock;
    qint64 exited_ms = -1;
    qint64 listed_ms = -1;
    connect(&other, &QProcess::finished, this, [&] { exited_ms = clock.elapsed(); });
    connect(fixture_.window().subjectsPage(), &SubjectsPage::refreshed, this, [&] {
        if (listed_ms < 0 && listed(QStringLiteral("S-OTHER"))) listed_ms = clock.elapsed();
    });
    clock.start();
    other.start();
    QVERIFY(other.waitForStarted());
    other.write(QByteArray(kAdminPassword) + '\n');
    other.closeWriteChannel();
    QTRY_VERIFY_WITH_TIMEOUT(exited_ms >= 0, 30000);  // the event loop runs meanwhile
    QVERIFY2(other.exitStatus() == QProcess::NormalExit && other.exitCode() == 0,
             other.readAllStandardError().constData());
    QTRY_VERIFY_WITH_TIMEOUT(listed(QStringLiteral("S-OTHER")), 1000);
    qInfo(
        "the other process exited at %lld ms, the Subjects page listed its subject at %lld ms "
        "(%lld ms after the exit)",
        exited_ms, listed_ms, listed_ms - exited_ms);
}

void LiveUpdatesTests::thisStationsOwnChangeRefreshesAFewTimesNotInALoop() {
    auto* page = fixture_.window().subjectsPage();
    QSignalSpy refreshed(page, &SubjectsPage::refreshed);
    // A write through the worker announced as the pages' edits do; its notices come back too.
    fixture_.worker().request<qint64>(
        this,
        [limits = fixture_.context().device_limits](db::Connection& c) {
            db::Subject s;
            s.code = "S-HERE";
            s.sex = 'F';
            s.birth_year = 1975;
            s.body_mass_kg = 70.0;
            s.height_m = 1.7;
            return static_cast<qint64>(db::SubjectRepository(c).add(s, limits));
        },
        [this](DbResult<qint64> r) {
            QVERIFY(r.ok());
            fixture_.worker().announce(DatabaseWorker::Change::Subjects, *r.value);
        });
    QTRY_VERIFY_WITH_TIMEOUT(listed(QStringLiteral("S-HERE")), 1000);
    QTest::qWait(500);
    const auto settled = refreshed.count();
    QVERIFY2(settled <= 2, qPrintable(QString::number(settled)));  // its own, its notice's
    QTest::qWait(500);
    QCOMPARE(refreshed.count(), settled);
}

// Shown, the Session page's subject picker takes another station's new subject by its notice.
void LiveUpdatesTests::theSessionPagesSubjectPickerFollowsAnotherStation() {
    fixture_.window().pages()->setCurrentWidget(fixture_.window().sessionPage());
    auto* picker = fixture_.find<QComboBox>(QStringLiteral("sessionSubjectPicker"));
    QVERIFY(picker->findText(QStringLiteral("S-PICKED")) < 0);
    addSubjectElsewhere("S-PICKED");
    QTRY_VERIFY_WITH_TIMEOUT(picker->findText(QStringLiteral("S-PICKED")) >= 0, 1000);
}

void LiveUpdatesTests::afterTheServerRestartsThePagesReadAgain() {
    ServerChanges* changes = fixture_.worker().serverChanges();
    QSignalSpy listening(changes, &ServerChanges::listeningChanged);
    QSignalSpy subjects(&fixture_.worker(), &DatabaseWorker::subjectsChanged);
    auto* status = fixture_.window().findChild<QLabel*>(QStringLiteral("serverStatus"));
    QVERIFY(status != nullptr);
    QCOMPARE(status->text(), QStringLiteral("Clinic server: connected"));
    server_->stop();
    QTRY_VERIFY_WITH_TIMEOUT(!changes->listening(), 10000);
    QCOMPARE(status->text(), QStringLiteral("Clinic server unreachable: trying again"));
    auto* notice = fixture_.window().findChild<QLabel*>(QStringLiteral("sessionServerNotice"));
    QVERIFY(notice != nullptr);
    QVERIFY(!notice->isHidden());  // the Session page says what happens to a session
    QVERIFY2(notice->text().contains(QStringLiteral("A session goes on")),
             qPrintable(notice->text()));
    // Shown while the server is away, the Session page says so in words and throws nothing.
    fixture_.window().pages()->setCurrentWidget(fixture_.window().sessionPage());
    QVERIFY(fixture_.window().sessionPage()->isVisible());
    QCOMPARE(changes->retryDelayMs(), 1000);
    QTRY_COMPARE_WITH_TIMEOUT(changes->retryDelayMs(), 2000, 5000);  // the first try failed
    // Added while nobody listens (the event loop does not run until the check below, and the
    // next try is 2 s away): only the re-read on reconnecting can show it.
    server_->start();
    addSubjectElsewhere("S-WHILE-AWAY");
    QTRY_VERIFY_WITH_TIMEOUT(changes->listening(), 15000);
    QCOMPARE(status->text(), QStringLiteral("Clinic server: connected"));
    QVERIFY(notice->isHidden());
    QTRY_VERIFY_WITH_TIMEOUT(listed(QStringLiteral("S-WHILE-AWAY")), 5000);
    QCOMPARE(listening.count(), 2);  // lost, then back
    // The window's own connection is open again: the Session page reads and starts sessions.
    QCOMPARE(fixture_.context().database.connection().queryInt(
                 "SELECT count(*) FROM subject WHERE code = 'S-WHILE-AWAY'"),
             1);
    QVERIFY(subjects.contains(QVariantList{qint64(0)}));  // every page told to re-read
    // Heard again afterwards: a subject from another connection comes by its notice.
    subjects.clear();
    addSubjectElsewhere("S-AFTER");
    QTRY_VERIFY_WITH_TIMEOUT(listed(QStringLiteral("S-AFTER")), 1000);
    QVERIFY(!subjects.contains(QVariantList{qint64(0)}));  // by its id, no re-read of all
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-tests"));
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::LiveUpdatesTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_live_updates.moc"
