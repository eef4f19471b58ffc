#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTest>

#include "db/subject_repository.h"
#include "subject_form_steps.h"
#include "ui/app/subjects/subject_form_dialog.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui/app/subjects/weights_history_model.h"
#include "ui_app_tests.h"

namespace exo::ui::test {
namespace {

SubjectFormDialog* openAddForm(UiAppFixture& f) { return openSubjectForm(f, "addSubjectButton"); }

// The required fields and an elbow range the therapist allows.
void fillValid(SubjectFormDialog* form, const QString& code) {
    fillRequiredSubjectFields(form, code);
    typeInto(form, "romElbowMinEdit", QStringLiteral("5"));
    typeInto(form, "romElbowMaxEdit", QStringLiteral("130"));
}

QLabel* label(SubjectFormDialog* form, const char* name) {
    return form->findChild<QLabel*>(QString::fromLatin1(name));
}

}  // namespace

void UiAppTests::aFirstStartSaysHowToAddASubject() {
    auto* hint = fixture_.find<QLabel>(QStringLiteral("subjectHistoryTitle"));
    QVERIFY(hint->text().contains(QStringLiteral("No subjects yet")));
    SubjectFormDialog* form = openAddForm(fixture_);
    QVERIFY(form != nullptr);
    fillValid(form, QStringLiteral("P-0001"));
    QTest::mouseClick(form->findChild<QPushButton*>(QStringLiteral("saveSubjectButton")),
                      Qt::LeftButton);
    QTRY_COMPARE(hint->text(), QStringLiteral("History of P-0001"));
}

void UiAppTests::subjectCreatedThroughTheForm() {
    SubjectFormDialog* form = openAddForm(fixture_);
    QVERIFY(form != nullptr);
    fillValid(form, QStringLiteral("P-0042"));
    form->findChild<QComboBox*>(QStringLiteral("dominantSideCombo"))->setCurrentIndex(2);
    QTest::mouseClick(form->findChild<QPushButton*>(QStringLiteral("saveSubjectButton")),
                      Qt::LeftButton);
    QTRY_VERIFY(fixture_.window().subjectsPage()->openForm() == nullptr);  // closed, deleted
    fixture_.settle();

    const auto stored =
        db::SubjectRepository(fixture_.database().connection()).findByCode("P-0042");
    QVERIFY(stored.has_value());
    QCOMPARE(stored->height_m, 1.72);
    QCOMPARE(stored->body_mass_kg, 72.5);
    QCOMPARE(stored->dominant_side, std::optional<std::string>("right"));
    QVERIFY(stored->rom[1].has_value());
    QVERIFY(qAbs(stored->rom[1]->max - 130.0 * M_PI / 180.0) < 1e-9);
    QVERIFY(!stored->rom[0].has_value());

    auto* table = fixture_.find<QTableView>(QStringLiteral("subjectTable"));
    QCOMPARE(table->model()->rowCount(), 1);
    QCOMPARE(table->model()->index(0, 0).data().toString(), QStringLiteral("P-0042"));
    QCOMPARE(table->model()->index(0, 4).data().toString(), QStringLiteral("1.72 m"));
    QCOMPARE(table->model()->index(0, 7).data().toString(), QStringLiteral("5° to 130°"));
    QCOMPARE(fixture_.window().subjectsPage()->currentSubjectCode(), QStringLiteral("P-0042"));
}

// verifies: RC-40 RC-43
void UiAppTests::heightOutOfRangeIsShownNextToTheField() {
    SubjectFormDialog* form = openAddForm(fixture_);
    QVERIFY(form != nullptr);
    fillValid(form, QStringLiteral("P-0043"));
    typeInto(form, "heightEdit", QStringLiteral("3.5"));
    QTest::mouseClick(form->findChild<QPushButton*>(QStringLiteral("saveSubjectButton")),
                      Qt::LeftButton);

    QLabel* height_error = label(form, "heightError");
    QVERIFY(height_error->isVisible());
    QCOMPARE(height_error->text(), QStringLiteral("Height must be between 1 and 2.3 m"));
    // Under the height field: the same column, just below it.
    auto* height = form->findChild<QLineEdit*>(QStringLiteral("heightEdit"));
    const QPoint field = height->mapTo(form, QPoint(0, height->height()));
    const QPoint error = height_error->mapTo(form, QPoint(0, 0));
    QVERIFY(error.y() >= field.y());
    QVERIFY(error.y() - field.y() < 40);
    QVERIFY(!label(form, "massError")->isVisible());
    QVERIFY(!label(form, "codeError")->isVisible());

    QVERIFY(form->isVisible());  // still open, nothing stored
    QCOMPARE(fixture_.database().connection().queryInt("SELECT count(*) FROM subject"), 0);
}

// verifies: RC-43
void UiAppTests::everyFaultyFieldHasItsOwnMessage() {
    SubjectFormDialog* form = openAddForm(fixture_);
    QVERIFY(form != nullptr);
    fillValid(form, QStringLiteral("Ana Lopez"));  // a name, not a code
    typeInto(form, "massEdit", QStringLiteral("300"));
    typeInto(form, "romElbowMinEdit", QStringLiteral("100"));
    typeInto(form, "romElbowMaxEdit", QStringLiteral("90"));
    QVERIFY(!form->save());
    QVERIFY(label(form, "codeError")->text().contains(QStringLiteral("never a name")));
    QCOMPARE(label(form, "massError")->text(),
             QStringLiteral("Body mass must be between 20 and 250 kg"));
    QCOMPARE(label(form, "romElbowError")->text(),
             QStringLiteral("The minimum must be below the maximum"));
    QVERIFY(!label(form, "heightError")->isVisible());
    typeInto(form, "romElbowMaxEdit", QStringLiteral("170"));  // beyond the device's 138°
    QVERIFY(!form->save());
    QVERIFY(label(form, "romElbowError")
                ->text()
                .contains(QStringLiteral("device's range, 0° to 138°")));
    QCOMPARE(fixture_.database().connection().queryInt("SELECT count(*) FROM subject"), 0);
}

void UiAppTests::theFormHoldsStillAndItsMessagesFollowTheTyping() {
    SubjectFormDialog* form = openAddForm(fixture_);
    QVERIFY(form != nullptr);
    auto* sex = form->findChild<QComboBox*>(QStringLiteral("sexCombo"));
    QVERIFY(sex->currentData().toString().isEmpty());  // nobody chose yet
    auto* height = form->findChild<QLineEdit*>(QStringLiteral("heightEdit"));
    auto* mass = form->findChild<QLineEdit*>(QStringLiteral("massEdit"));
    const int height_y = height->mapTo(form, QPoint(0, 0)).y();
    const int mass_y = mass->mapTo(form, QPoint(0, 0)).y();

    typeInto(form, "codeEdit", QStringLiteral("P-0044"));
    typeInto(form, "birthYearEdit", QStringLiteral("1961"));
    typeInto(form, "massEdit", QStringLiteral("72.5"));
    typeInto(form, "heightEdit", QStringLiteral("3.5"));
    QVERIFY(!form->save());
    QCOMPARE(label(form, "sexError")->text(), QStringLiteral("Choose F or M"));
    QVERIFY(label(form, "heightError")->isVisible());
    // The messages took no room from the fields: nothing moved.
    QCOMPARE(height->mapTo(form, QPoint(0, 0)).y(), height_y);
    QCOMPARE(mass->mapTo(form, QPoint(0, 0)).y(), mass_y);

    // A valid value takes its message away as it is typed, before any save.
    typeInto(form, "heightEdit", QStringLiteral("1.72"));
    QVERIFY(!label(form, "heightError")->isVisible());
    QVERIFY(label(form, "sexError")->isVisible());
    sex->setCurrentIndex(sex->findData(QStringLiteral("M")));
    QVERIFY(!label(form, "sexError")->isVisible());
    QCOMPARE(height->mapTo(form, QPoint(0, 0)).y(), height_y);
    // A field not complained about is not judged while it is typed.
    typeInto(form, "massEdit", QStringLiteral("3"));
    QVERIFY(!label(form, "massError")->isVisible());
    QCOMPARE(fixture_.database().connection().queryInt("SELECT count(*) FROM subject"), 0);
}

void UiAppTests::editAndArchiveASubject() {
    addSubjectWithElbowRange(fixture_.database(), "S-01");
    SubjectsPage* page = fixture_.window().subjectsPage();
    page->refresh();
    fixture_.settle();
    page->selectSubject(QStringLiteral("S-01"));
    QTest::mouseClick(fixture_.find<QPushButton>(QStringLiteral("editSubjectButton")),
                      Qt::LeftButton);
    SubjectFormDialog* form = page->openForm();
    QVERIFY(form != nullptr);
    QVERIFY(form->findChild<QLineEdit*>(QStringLiteral("codeEdit"))->isReadOnly());
    typeInto(form, "massEdit", QStringLiteral("66"));
    QVERIFY(form->save());
    fixture_.settle();
    QCOMPARE(db::SubjectRepository(fixture_.database().connection()).getByCode("S-01").body_mass_kg,
             66.0);

    QTest::mouseClick(fixture_.find<QPushButton>(QStringLiteral("archiveSubjectButton")),
                      Qt::LeftButton);
    fixture_.settle();
    QVERIFY(db::SubjectRepository(fixture_.database().connection()).getByCode("S-01").archived);
    auto* table = fixture_.find<QTableView>(QStringLiteral("subjectTable"));
    QCOMPARE(table->model()->rowCount(), 0);  // archived ones are hidden...
    fixture_.find<QCheckBox>(QStringLiteral("showArchivedCheck"))->setChecked(true);
    fixture_.settle();
    QCOMPARE(table->model()->rowCount(), 1);  // ...until asked for
}

void UiAppTests::searchFiltersTheTable() {
    addSubjectWithElbowRange(fixture_.database(), "A-100");
    addSubjectWithElbowRange(fixture_.database(), "B-200");
    fixture_.window().subjectsPage()->refresh();
    fixture_.settle();
    auto* table = fixture_.find<QTableView>(QStringLiteral("subjectTable"));
    QCOMPARE(table->model()->rowCount(), 2);
    QTest::keyClicks(fixture_.find<QLineEdit>(QStringLiteral("subjectSearch")),
                     QStringLiteral("b-2"));
    QCOMPARE(table->model()->rowCount(), 1);
    QCOMPARE(table->model()->index(0, 0).data().toString(), QStringLiteral("B-200"));
}

// The Subjects page's list of learned sets: a set of a session that did not complete
// says so (it is kept, but only used on purpose).
// verifies: RC-29
void UiAppTests::weightsOfAnUnfinishedSessionAreMarked() {
    db::WeightsRecord completed;
    completed.version = 1;
    completed.session_id = 4;
    completed.session_status = db::SessionStatus::Completed;
    db::WeightsRecord aborted = completed;
    aborted.version = 2;
    aborted.session_id = 5;
    aborted.session_status = db::SessionStatus::Aborted;
    db::WeightsRecord orphan;
    orphan.version = 3;
    WeightsHistoryModel model;
    model.setWeights({completed, aborted, orphan});
    const auto from = [&](int row) {
        return model.index(row, WeightsHistoryModel::FromSession).data().toString();
    };
    QCOMPARE(from(0), QStringLiteral("#4"));
    QCOMPARE(from(1), QStringLiteral("#5 (aborted: not offered by default)"));
    QCOMPARE(from(2), QStringLiteral("not from a session"));
}

}  // namespace exo::ui::test
