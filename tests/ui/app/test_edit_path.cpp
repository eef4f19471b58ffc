// The edit path: writes through the database worker (the window never waits on the file),
// undo and redo of the edits, typed refusals on their fields, and the lists kept fresh by
// the change signals.
#include <algorithm>

#include <sqlite3.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QTabWidget>
#include <QTableView>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "db/exercise_repository.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "subject_form_steps.h"
#include "ui/app/exercises/exercise_table_model.h"
#include "ui/app/exercises/exercises_page.h"
#include "ui/app/history/history_page.h"
#include "ui/app/session/session_page.h"
#include "ui/app/subjects/subject_form_dialog.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/window/translation.h"
#include "ui_app_tests.h"

namespace exo::ui::test {
namespace {

QString errorText(QWidget* form, const char* name) {
    auto* l = form->findChild<QLabel*>(QString::fromLatin1(name));
    return l != nullptr && l->isVisible() ? l->text() : QString();
}

// The longest wait between two ticks of a 5 ms timer on the GUI thread, while it runs.
class EventLoopProbe : public QObject {
  public:
    EventLoopProbe() {
        timer_.setInterval(5);
        QObject::connect(&timer_, &QTimer::timeout, this,
                         [this] { max_gap_ms_ = std::max(max_gap_ms_, clock_.restart()); });
        clock_.start();
        timer_.start();
    }
    qint64 maxGapMs() const { return max_gap_ms_; }

  private:
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 max_gap_ms_ = 0;
};

void setSpin(UiAppFixture& f, const char* name, double value) {
    auto* spin = f.find<QDoubleSpinBox>(QString::fromLatin1(name));
    QVERIFY2(spin != nullptr, name);
    spin->setValue(value);
}

void newExercise(UiAppFixture& f, const QString& name) {
    f.window().pages()->setCurrentWidget(f.window().exercisesPage());
    QTest::mouseClick(f.find<QPushButton>(QStringLiteral("newExerciseButton")), Qt::LeftButton);
    f.find<QLineEdit>(QStringLiteral("exerciseNameEdit"))->setText(name);
}

// A finished session row, as the session's recorder writes it on its own connection.
void recordFinishedSession(db::Connection& c, std::int64_t subject_id) {
    db::SessionRepository sessions(c);
    db::SessionStart start;
    start.subject_id = subject_id;
    start.exercise_name = "paper";
    start.controller_kind = "nn-itsm";
    start.backend = "simulator";
    start.realtime = true;
    const auto id = sessions.begin(start);
    db::SessionEnd end;
    end.status = db::SessionStatus::Completed;
    end.end_reason = "completed";
    // Built at run time: GCC 12 sees a copy of the literal "{}" as maybe uninitialized.
    const std::string empty_object = QStringLiteral("{}").toStdString();
    end.timing_json = empty_object;
    end.metrics_json = empty_object;
    sessions.finish(id, end);
}

}  // namespace

void UiAppTests::saveWaitsForALockedFileWithoutFreezing() {
    // Another writer (the recorder, another program) holds the write lock for 3 s.
    sqlite3* other = nullptr;
    QCOMPARE(sqlite3_open(fixture_.database().path().c_str(), &other), SQLITE_OK);
    QCOMPARE(sqlite3_exec(other, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
    QTimer::singleShot(3000, [other] { sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr); });

    SubjectFormDialog* form = openSubjectForm(fixture_, "addSubjectButton");
    QVERIFY(form != nullptr);
    fillRequiredSubjectFields(form, QStringLiteral("P-0300"));
    const EventLoopProbe probe;
    auto* save = form->findChild<QPushButton*>(QStringLiteral("saveSubjectButton"));
    QTest::mouseClick(save, Qt::LeftButton);
    QVERIFY(form->saving());
    QTest::qWait(500);  // the lock still held: the form says it is saving, and waits
    QVERIFY(form->saving());
    QCOMPARE(save->text(), QStringLiteral("Saving…"));
    QVERIFY(!save->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(fixture_.window().subjectsPage()->openForm() == nullptr, 10000);
    const qint64 gap = probe.maxGapMs();
    sqlite3_close(other);
    qInfo("largest gap between event-loop ticks during the locked save: %lld ms",
          static_cast<long long>(gap));
    // A save on the GUI thread would hold the loop for the lock's 3 s; the bound leaves room
    // for a loaded machine's scheduling (111 ms seen with two builds running), not for that.
    QVERIFY2(gap < 1000, qPrintable(QStringLiteral("the event loop stalled %1 ms").arg(gap)));
    QVERIFY(db::SubjectRepository(fixture_.database().connection()).findByCode("P-0300"));
    fixture_.settle();
    QCOMPARE(fixture_.window().subjectsPage()->currentSubjectCode(), QStringLiteral("P-0300"));
}

void UiAppTests::subjectEditIsUndoneAndRedone() {
    addSubjectWithElbowRange(fixture_.database(), "S-01");  // 64 kg
    SubjectsPage* page = fixture_.window().subjectsPage();
    page->refresh();
    fixture_.settle();
    page->selectSubject(QStringLiteral("S-01"));
    SubjectFormDialog* form = openSubjectForm(fixture_, "editSubjectButton");
    QVERIFY(form != nullptr);
    typeInto(form, "massEdit", QStringLiteral("66"));
    QVERIFY(form->save());
    fixture_.settle();
    const auto mass = [&] {
        return db::SubjectRepository(fixture_.database().connection())
            .getByCode("S-01")
            .body_mass_kg;
    };
    QCOMPARE(mass(), 66.0);
    auto* table = fixture_.find<QTableView>(QStringLiteral("subjectTable"));
    QUndoStack& undo = fixture_.undo();
    QVERIFY(undo.canUndo());
    QCOMPARE(undo.undoText(), QStringLiteral("Edit subject S-01"));

    auto* undo_action = fixture_.window().findChild<QAction*>(QStringLiteral("undoAction"));
    QVERIFY(undo_action != nullptr && undo_action->isEnabled());
    undo_action->trigger();  // Edit > Undo
    fixture_.settle();
    QCOMPARE(mass(), 64.0);
    QCOMPARE(table->model()->index(0, 3).data().toString(), QStringLiteral("64.0 kg"));
    QVERIFY(undo.canRedo());
    undo.redo();
    fixture_.settle();
    QCOMPARE(mass(), 66.0);
    QCOMPARE(table->model()->index(0, 3).data().toString(), QStringLiteral("66.0 kg"));
}

void UiAppTests::exerciseCreationIsUndoneAndRedone() {
    newExercise(fixture_, QStringLiteral("slow elbow"));
    ExercisesPage* page = fixture_.window().exercisesPage();
    QVERIFY(page->save());
    fixture_.settle();
    const auto stored = [&] {
        return db::ExerciseRepository(fixture_.database().connection())
            .findByName("slow elbow")
            .has_value();
    };
    QVERIFY(stored());
    QCOMPARE(page->currentExerciseName(), QStringLiteral("slow elbow"));
    QCOMPARE(fixture_.undo().undoText(), QStringLiteral("Add exercise slow elbow"));
    fixture_.undo().undo();
    fixture_.settle();
    QVERIFY(!stored());
    auto* library = fixture_.find<QTableView>(QStringLiteral("exerciseTable"));
    for (int row = 0; row < library->model()->rowCount(); ++row) {
        QVERIFY(library->model()->index(row, 0).data().toString() != QStringLiteral("slow elbow"));
    }
    fixture_.undo().redo();
    fixture_.settle();
    QVERIFY(stored());
    QVERIFY(
        static_cast<ExerciseTableModel*>(library->model())->rowOf(QStringLiteral("slow elbow")) >=
        0);
}

// verifies: RC-40
void UiAppTests::duplicateCodeAndNameLandOnTheirFields() {
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    SubjectFormDialog* form = openSubjectForm(fixture_, "addSubjectButton");
    QVERIFY(form != nullptr);
    fillRequiredSubjectFields(form, QStringLiteral("P-0042"));
    QVERIFY(form->save());  // only the database knows the code is taken
    fixture_.settle();
    QVERIFY(form->isVisible());
    QCOMPARE(errorText(form, "codeError"),
             QStringLiteral("Another subject already has this code: choose another"));
    QCOMPARE(errorText(form, "massError"), QString());
    form->reject();

    newExercise(fixture_, QStringLiteral("paper"));      // the preset's name
    QVERIFY(fixture_.window().exercisesPage()->save());  // only the database knows it is taken
    fixture_.settle();
    QCOMPARE(errorText(fixture_.window().exercisesPage(), "exerciseNameError"),
             QStringLiteral("Another exercise already has this name: choose another."));
}

// verifies: RC-43
void UiAppTests::fieldErrorsAreWordedInFrench() {
    struct BackToEnglish {
        ~BackToEnglish() {
            installTranslation(*QCoreApplication::instance(), QStringLiteral("en"));
        }
    } restore;
    QVERIFY(installTranslation(*QCoreApplication::instance(), QStringLiteral("fr")));
    fixture_.reopenWindow();
    SubjectFormDialog* form = openSubjectForm(fixture_, "addSubjectButton");
    QVERIFY(form != nullptr);
    fillRequiredSubjectFields(form, QStringLiteral("Ana Lopez"));
    typeInto(form, "massEdit", QStringLiteral("300"));
    typeInto(form, "heightEdit", QStringLiteral("3,5"));
    typeInto(form, "birthYearEdit", QStringLiteral("1850"));
    typeInto(form, "romElbowMinEdit", QStringLiteral("100"));
    typeInto(form, "romElbowMaxEdit", QStringLiteral("90"));
    QVERIFY(!form->save());
    QCOMPARE(errorText(form, "codeError"),
             QStringLiteral("Utilisez uniquement des lettres, des chiffres, « - » et « _ » : un "
                            "code pseudonyme, jamais un nom"));
    QCOMPARE(errorText(form, "massError"),
             QStringLiteral("La masse corporelle doit être comprise entre 20 et 250 kg"));
    QCOMPARE(errorText(form, "heightError"),
             QStringLiteral("La taille doit être comprise entre 1 et 2,3 m"));
    QVERIFY2(errorText(form, "birthYearError").startsWith(QStringLiteral("L'année de naissance")),
             qPrintable(errorText(form, "birthYearError")));
    QCOMPARE(errorText(form, "romElbowError"),
             QStringLiteral("Le minimum doit être inférieur au maximum"));
    QCOMPARE(errorText(form, "sexError"), QString());
    form->reject();
}

// verifies: RC-24 RC-43
void UiAppTests::rampInTooShortSaysHowLong() {
    newExercise(fixture_, QStringLiteral("quick start"));
    setSpin(fixture_, "shoulderBSpin", 30.0);  // 0.52 rad/s at full amplitude: within limits
    setSpin(fixture_, "shoulderOmegaSpin", 1.0);
    setSpin(fixture_, "durationSpin", 60.0);
    setSpin(fixture_, "rampInSpin", 0.2);  // but rising to it in 0.2 s is too fast
    ExercisesPage* page = fixture_.window().exercisesPage();
    const QString advice = errorText(page, "rampInError");
    static const QRegularExpression at_least(
        QStringLiteral(R"(^Make the ramp-in longer \(at least (\d+\.\d) s\)\.$)"));
    const auto m = at_least.match(advice);
    QVERIFY2(m.hasMatch(), qPrintable(advice));
    QVERIFY(!page->verdict().ok());
    const QString problems = errorText(page, "exerciseCheckProblems");
    QVERIFY2(!problems.contains(QStringLiteral("Lower the amplitude")), qPrintable(problems));
    // The advised ramp-in is enough, and a tenth of a second less is not.
    const double seconds = m.captured(1).toDouble();
    setSpin(fixture_, "rampInSpin", seconds);
    QCOMPARE(errorText(page, "rampInError"), QString());
    QVERIFY(page->verdict().ok());
    setSpin(fixture_, "rampInSpin", seconds - 0.1);
    QVERIFY(!errorText(page, "rampInError").isEmpty());
}

void UiAppTests::theClosedPageReopens() {
    fixture_.window().pages()->setCurrentIndex(3);  // History
    QVERIFY(fixture_.window().close());
    fixture_.reopenWindow();
    QCOMPARE(fixture_.window().pages()->currentIndex(), 3);
    QCOMPARE(fixture_.window().pages()->currentWidget(),
             static_cast<QWidget*>(fixture_.window().historyPage()));
    fixture_.window().pages()->setCurrentIndex(2);  // Session
    QVERIFY(fixture_.window().close());
    fixture_.reopenWindow();
    QCOMPARE(fixture_.window().pages()->currentWidget(),
             static_cast<QWidget*>(fixture_.window().sessionPage()));
}

void UiAppTests::aSessionsEndRefreshesTheLists() {
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    SubjectsPage* page = fixture_.window().subjectsPage();
    page->refresh();
    fixture_.settle();
    page->selectSubject(QStringLiteral("P-0042"));
    fixture_.settle();
    auto* sessions = fixture_.find<QTableView>(QStringLiteral("subjectSessionTable"));
    QCOMPARE(sessions->model()->rowCount(), 0);
    auto* history = fixture_.find<QTableView>(QStringLiteral("historyTable"));
    QCOMPARE(history->model()->rowCount(), 0);

    // What the session's own recorder connection writes, then the page's signal.
    db::Connection recorder = fixture_.database().openAnotherConnection();
    recordFinishedSession(
        recorder, db::SubjectRepository(fixture_.database().connection()).getByCode("P-0042").id);
    emit fixture_.window().sessionPage()->sessionEnded();

    QTRY_COMPARE(sessions->model()->rowCount(), 1);
    QTRY_COMPARE(history->model()->rowCount(), 1);
}

void UiAppTests::theLibraryShowsWholeNames() {
    db::ExerciseRecord r;
    r.exercise = paperProtocol();
    r.exercise.name = "shoulder and elbow, slow, for the first week";
    r.exercise.start_position.reset();
    db::ExerciseRepository(fixture_.database().connection())
        .add(r, fixture_.context().device_limits);
    fixture_.window().exercisesPage()->refresh();
    fixture_.window().pages()->setCurrentWidget(fixture_.window().exercisesPage());
    fixture_.settle();
    auto* library = fixture_.find<QTableView>(QStringLiteral("exerciseTable"));
    const auto* model = static_cast<ExerciseTableModel*>(library->model());
    const int row = model->rowOf(QString::fromStdString(r.exercise.name));
    QVERIFY(row >= 0);
    const QString shown = model->index(row, ExerciseTableModel::Name).data().toString();
    QCOMPARE(shown, QString::fromStdString(r.exercise.name));
    // The column is as wide as the name (with the cell's margins), so nothing is cut.
    const int needed = library->fontMetrics().horizontalAdvance(shown);
    QVERIFY2(library->columnWidth(ExerciseTableModel::Name) >= needed,
             qPrintable(QStringLiteral("%1 < %2")
                            .arg(library->columnWidth(ExerciseTableModel::Name))
                            .arg(needed)));
}

}  // namespace exo::ui::test
