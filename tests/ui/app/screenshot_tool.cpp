// exorehab_ui_screenshots OUTDIR [en|fr]: the main window over a seeded database in a
// temporary HOME, logged in as an administrator, at the screen's size (xvfb-run -s "-screen 0
// 1366x768x24"), each page (and the subject form with a fault, an exercise that does not fit)
// saved as PNG, real sessions (running, paused, stopped, History, the stopped session's PDF
// first page, an assessment and its card), then the first-administrator and login dialogs,
// the accounts and the lock screen over a running session, for looking at them as a
// therapist would. Run it under xvfb-run (or QT_QPA_PLATFORM=offscreen). Not a test: it
// asserts nothing.
#include <cstdio>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGuiApplication>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include "core/control/learned_state_blob.h"
#include "db/commissioning_repository.h"
#include "db/session_audit.h"
#include "db/session_repository.h"
#include "db/station_name.h"
#include "db/weights_repository.h"
#include "impedance_history.h"
#include "screenshot_sessions.h"
#include "services/records/session_records.h"
#include "services/records/subject_records.h"
#include "services/station/station_check.h"
#include "services/station/station_check_record.h"
#include "ui/app/accounts/account_requests.h"
#include "ui/app/accounts/accounts_dialog.h"
#include "ui/app/accounts/first_admin_dialog.h"
#include "ui/app/accounts/lock_screen.h"
#include "ui/app/accounts/login_dialog.h"
#include "ui/app/accounts/login_form.h"
#include "ui/app/common/units.h"
#include "ui/app/exercises/exercises_page.h"
#include "ui/app/history/history_page.h"
#include "ui/app/impedance/impedance_result_card.h"
#include "ui/app/impedance/impedance_trend_panel.h"
#include "ui/app/session/session_page.h"
#include "ui/app/subjects/subject_form_dialog.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/window/about_box.h"
#include "ui/app/window/translation.h"
#include "ui/app/window/window_access.h"
#include "ui_app_fixture.h"

namespace {

using namespace exo;

// Subjects, two sessions of P-0042 with their learned weights, and their audit rows by `who`
// (start, end, weights saved), as a session run writes them.
void seed(db::Database& database, const db::AuditUser& who) {
    ui::test::addSubjectWithElbowRange(database, "P-0042");
    db::Subject s;
    s.code = "P-0107";
    s.sex = 'M';
    s.birth_year = 1958;
    s.body_mass_kg = 88.0;
    s.height_m = 1.81;
    s.dominant_side = "left";
    s.rom[0] = db::RangeOfMotion{ui::toRadians(-10), ui::toRadians(95)};
    s.notes = "post-stroke, right side; tires after 20 min";
    db::SubjectRepository(database.connection()).add(s, PlantParams{}.limits);
    s.code = "P-0003";
    s.sex = 'F';
    s.height_m = 1.58;
    s.body_mass_kg = 55.0;
    s.rom = {};
    s.notes.clear();
    db::SubjectRepository(database.connection()).add(s, PlantParams{}.limits);

    const auto subject = db::SubjectRepository(database.connection()).getByCode("P-0042");
    db::SessionRepository sessions(database.connection());
    for (int i = 0; i < 2; ++i) {
        db::SessionStart start;
        start.subject_id = subject.id;
        start.exercise_name = "paper";
        start.controller_kind = "nn-itsm";
        start.backend = "simulator";
        start.realtime = true;
        const auto id = sessions.begin(start);
        const db::SessionAudit audit{who, "P-0042"};
        db::auditSessionStart(database.connection(), audit, id, "paper", "nn-itsm", "sim", nullptr);
        db::SessionEnd end;
        end.status = i == 0 ? db::SessionStatus::Completed : db::SessionStatus::Aborted;
        end.end_reason = i == 0 ? "completed" : "emergency stop (key)";
        db::EndCause cause(i == 0 ? db::EndCode::Completed : db::EndCode::SafeState);
        if (i == 1) {
            cause.event_code = static_cast<int>(EventCode::EmergencyStop);
            cause.t = 12.4;
        }
        end.end_cause = cause;
        end.timing_json = "{}";
        end.metrics_json = "{}";
        sessions.finish(id, end);
        {  // kept for the aborted session too: listed, not offered by default
            LearnedState st{"nn-itsm", 2, {3, 3, 3, 3}, std::vector<double>(24, 0.1 * (i + 1))};
            try {
                const db::WeightsRecord saved =
                    db::WeightsRepository(database.connection())
                        .save(subject.id, "nn-itsm", encodeLearnedState(st), id);
                db::auditSessionEnd(database.connection(), audit, id, db::toString(end.status),
                                    end.end_reason, &saved);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "weights not seeded: %s\n", e.what());
            }
        }
    }
}

// The screen the tool runs on (xvfb-run -s "-screen 0 1366x768x24"): the window fills it.
QSize screenSize() { return QGuiApplication::primaryScreen()->availableGeometry().size(); }

void save(QWidget* w, const QString& path) {
    QCoreApplication::processEvents();
    if (!w->grab().save(path)) std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
    std::printf("%s\n", qPrintable(path));
}

// The first administrator with a short password, the login after a wrong password, and
// the lock screen over a running session.
void accountScreens(ui::test::UiAppFixture& f, const QString& prefix) {
    {
        ui::FirstAdminDialog first(f.context());
        first.open();
        first.findChild<QLineEdit*>("firstAdminUserEdit")->setText("amartin");
        first.findChild<QLineEdit*>("firstAdminDisplayEdit")->setText("Anna Martin");
        first.findChild<QLineEdit*>("firstAdminPasswordEdit")->setText("physio");
        save(&first, prefix + "-first-admin.png");
    }
    {
        ui::LoginDialog login(f.context());
        login.open();
        login.form()->setUserName("admin");
        login.form()->passwordEdit()->setText("not-the-password");
        QTest::mouseClick(login.form()->button(), Qt::LeftButton);
        if (!QTest::qWaitFor([&] { return login.form()->button()->isEnabled(); }, 10000))
            std::fprintf(stderr, "the login did not answer\n");
        save(&login, prefix + "-login.png");
    }
    ui::MainWindow& w = f.window();
    w.access()->openAccounts();
    f.settle();
    {  // a name that is taken: the service's refusal, in the dialog's words
        ui::AccountsDialog* d = w.access()->accountsDialog();
        d->findChild<QLineEdit*>("accountUserEdit")->setText("admin");
        d->findChild<QLineEdit*>("accountDisplayEdit")->setText("Bruno Noël");
        d->findChild<QLineEdit*>("accountPasswordEdit")->setText("first-password-1");
        d->findChild<QLineEdit*>("accountRepeatEdit")->setText("first-password-1");
        QSignalSpy changed(d, &ui::AccountsDialog::changed);
        d->findChild<QPushButton*>("accountAddButton")->click();
        if (!changed.wait(10000)) std::fprintf(stderr, "the accounts dialog did not answer\n");
    }
    save(w.access()->accountsDialog(), prefix + "-accounts.png");
    w.access()->accountsDialog()->close();
    ui::SessionPage* session = w.sessionPage();
    w.pages()->setCurrentWidget(session);
    w.resize(screenSize());
    session->refresh();
    auto* subject = session->findChild<QComboBox*>("sessionSubjectPicker");
    subject->setCurrentIndex(subject->findText("P-0042"));
    session->findChild<QPushButton*>("sessionStartButton")->click();
    QTest::qWait(6000);                            // on the approach or into the exercise
    w.pages()->setCurrentWidget(w.historyPage());  // the banner keeps the session in view
    QTest::qWait(500);
    save(&w, prefix + "-session-banner.png");
    w.pages()->setCurrentWidget(session);
    w.access()->lock();
    QTest::qWait(500);
    save(&w, prefix + "-lock-screen.png");
    w.access()->lockScreen()->emergencyStopButton()->click();
    if (!QTest::qWaitFor([&] { return !session->sessionRunning(); }, 60000))
        std::fprintf(stderr, "the session did not stop\n");
    QTest::qWait(500);
    save(&w, prefix + "-lock-screen-after-estop.png");
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-screenshots"));
    if (argc < 2) {
        std::fprintf(stderr, "usage: exorehab_ui_screenshots OUTDIR [en|fr]\n");
        return 2;
    }
    const QString out = QString::fromLocal8Bit(argv[1]);
    const QString lang = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QStringLiteral("en");
    QDir().mkpath(out);
    ui::installTranslation(app, lang);
    ui::test::UiAppFixture f;
    f.setUp();
    seed(f.database(), accounts::auditUser(f.user().actor()));
    {  // an edit, an export and a failed login, for the Audit page's "what changed"
        db::Connection& c = f.database().connection();
        db::Subject s = db::SubjectRepository(c).getByCode("P-0042");
        s.notes = "tires after 15 min";
        s.body_mass_kg += 1.5;
        records::SubjectRecords(c, f.user().actor()).update(s, PlantParams{}.limits);
        records::recordReportExport(c, f.user().actor(),
                                    {1, "P-0042", "/home/admin/reports/P-0042-session-1.pdf"});
        (void)ui::accountService(c, f.context().password_cost)
            .login("admin", "not-the-password", "gui");
    }
    ui::test::seedImpedanceHistory(f.database(), "P-0107");
    {  // the Device page: this station's commissioning record and a check that found a stall
        db::Connection& c = f.database().connection();
        db::CommissioningRow row;
        row.station = db::stationName();
        row.backend = "can:can0";
        row.created_at = "2026-12-24T07:42:10.000Z";
        row.user_id = f.user().actor().user_id;
        row.ok = true;
        row.outcome = "homed";
        row.no_patient_confirmed = "prompt";
        row.shoulder_serial = 0x3A6B1201;
        row.elbow_serial = 0x3A6B1202;
        row.record_json = "{}";
        db::CommissioningRepository(c).insert(row);
        services::StationCheckOptions o;
        o.duration = 1.0;
        services::parseStationInjection("stall:61@0.4", o);
        services::storeStationCheck(c, services::runStationCheck(o), f.user().actor().user_id);
    }
    f.reopenWindow();
    ui::MainWindow& w = f.window();
    f.settle();
    w.resize(screenSize());
    w.subjectsPage()->selectSubject(QStringLiteral("P-0042"));
    f.settle();
    const QString names[] = {"subjects", "exercises", "session", "history", "device", "audit"};
    for (int i = 0; i < 6; ++i) {
        w.pages()->setCurrentIndex(i);
        f.settle();  // a page reads through the database worker when shown
        save(&w, out + "/" + lang + "-" + names[i] + ".png");
    }
    // Help > About, and Quit (Ctrl+Q) while a session runs: the question before anything stops.
    ui::showAboutBox(&w);
    if (auto* about = w.findChild<QMessageBox*>("aboutBox")) {
        f.settle();
        save(about, out + "/" + lang + "-about.png");
        about->close();
    }
    w.setCloseGuard([] { return true; }, [](std::function<void()>) {});
    w.findChild<QAction*>("quitAction")->trigger();
    if (QMessageBox* question = w.closeQuestion()) {
        f.settle();
        save(question, out + "/" + lang + "-quit-during-session.png");
        question->findChild<QPushButton*>("keepRunningButton")->click();
    }
    f.settle();
    w.setCloseGuard([&w] { return w.sessionPage()->sessionRunning(); },
                    [&w](std::function<void()> stopped) { w.sessionPage()->stopThen(stopped); });
    // The subject form with a height of 3.5 m.
    w.pages()->setCurrentIndex(0);
    w.subjectsPage()->addSubject();
    ui::SubjectFormDialog* form = w.subjectsPage()->openForm();
    form->findChild<QLineEdit*>("codeEdit")->setText("P-0200");
    form->findChild<QLineEdit*>("birthYearEdit")->setText("1970");
    form->findChild<QLineEdit*>("massEdit")->setText("70");
    form->findChild<QLineEdit*>("heightEdit")->setText("3.5");
    form->save();
    save(form, out + "/" + lang + "-subject-form-error.png");
    form->reject();
    // An exercise beyond P-0042's elbow range.
    w.pages()->setCurrentIndex(1);
    w.exercisesPage()->newExercise();
    w.findChild<QDoubleSpinBox*>("elbowASpin")->setValue(100);
    w.findChild<QDoubleSpinBox*>("elbowBSpin")->setValue(52);
    w.findChild<QDoubleSpinBox*>("elbowOmegaSpin")->setValue(0.3);
    w.findChild<QDoubleSpinBox*>("shoulderBSpin")->setValue(60);
    w.findChild<QDoubleSpinBox*>("shoulderOmegaSpin")->setValue(3);
    w.exercisesPage()->setCheckSubject("P-0042");
    save(&w, out + "/" + lang + "-exercise-refused.png");
    // P-0107's joint impedance: three assessments on a day, a session, one a week later.
    w.pages()->setCurrentIndex(0);
    w.subjectsPage()->selectSubject(QStringLiteral("P-0107"));
    w.findChild<QTabWidget*>("subjectHistoryTabs")
        ->setCurrentWidget(w.subjectsPage()->impedanceTrend());
    f.settle();
    save(&w, out + "/" + lang + "-subjects-impedance.png");
    // The Session page's result card of an assessment: the shoulder fitted, the elbow not.
    w.pages()->setCurrentIndex(2);
    db::StoredImpedance fit;
    fit.session_id = 12;
    fit.from_assessment = true;
    fit.joints[0] = ui::test::seededJoint(3.2, true);
    fit.joints[1].reason = {db::NotFittedCode::TooSlow, 1, 0.031, 0.05};
    fit.joints[1].why_not =
        "too slow: the elbow never moved faster than 0.031 rad/s (a fit needs more than 0.05 "
        "rad/s)";
    w.sessionPage()->impedanceCard()->showResult(12, fit);
    save(&w, out + "/" + lang + "-session-assessment-result.png");
    // The session the account screens run is an ordinary one: no assessment card (as after
    // "New session"), which would make the window taller than the screen.
    w.sessionPage()->impedanceCard()->clear();
    // Real sessions: running, paused, stopped; History; the report; an assessment and its card.
    ui::test::sessionStateScreens(f, out + "/" + lang);
    accountScreens(f, out + "/" + lang);
    f.tearDown();
    return 0;
}
