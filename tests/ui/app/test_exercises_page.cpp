#include <cmath>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>

#include "db/exercise_repository.h"
#include "db/statement.h"
#include "ui/app/exercises/exercises_page.h"
#include "ui/app/exercises/trajectory_preview.h"
#include "ui/plot/plot_widget.h"
#include "ui_app_tests.h"

namespace exo::ui::test {
namespace {

void setSpin(UiAppFixture& f, const char* name, double value) {
    auto* spin = f.find<QDoubleSpinBox>(QString::fromLatin1(name));
    QVERIFY2(spin != nullptr, name);
    QVERIFY2(spin->isEnabled(), name);
    spin->setValue(value);
}

int storedExercises(UiAppFixture& f, const char* name) {
    auto st = f.database().connection().prepare("SELECT count(*) FROM exercise WHERE name = ?");
    st.bind(1, name);
    st.step();
    return static_cast<int>(st.getInt(0));
}

void newExercise(UiAppFixture& f, const QString& name) {
    f.window().pages()->setCurrentWidget(f.window().exercisesPage());
    QTest::mouseClick(f.find<QPushButton>(QStringLiteral("newExerciseButton")), Qt::LeftButton);
    auto* edit = f.find<QLineEdit>(QStringLiteral("exerciseNameEdit"));
    QVERIFY(edit->isEnabled());
    edit->setText(name);
}

}  // namespace

void UiAppTests::presetIsReadOnlyAndCanBeDuplicated() {
    ExercisesPage* page = fixture_.window().exercisesPage();
    QCOMPARE(page->currentExerciseName(), QStringLiteral("paper"));
    auto* a = fixture_.find<QDoubleSpinBox>(QStringLiteral("shoulderASpin"));
    QVERIFY(!a->isEnabled());
    QCOMPARE(a->value(), 18.0);  // pi/10 in degrees
    QCOMPARE(fixture_.find<QDoubleSpinBox>(QStringLiteral("elbowPhiSpin"))->value(), -90.0);
    QVERIFY(!fixture_.find<QPushButton>(QStringLiteral("saveExerciseButton"))->isEnabled());
    QVERIFY(fixture_.find<QLabel>(QStringLiteral("readOnlyHint"))
                ->text()
                .contains(QStringLiteral("preset")));
    QVERIFY(!page->save());

    QTest::mouseClick(fixture_.find<QPushButton>(QStringLiteral("duplicateExerciseButton")),
                      Qt::LeftButton);
    QVERIFY(a->isEnabled());
    QCOMPARE(fixture_.find<QLineEdit>(QStringLiteral("exerciseNameEdit"))->text(),
             QStringLiteral("paper copy"));
    QVERIFY(page->verdict().ok());
    QVERIFY(fixture_.find<QPushButton>(QStringLiteral("saveExerciseButton"))->isEnabled());
    setSpin(fixture_, "durationSpin", 20.0);
    QVERIFY(page->save());
    fixture_.settle();
    const auto copy =
        db::ExerciseRepository(fixture_.database().connection()).getByName("paper copy");
    QCOMPARE(copy.exercise.duration, 20.0);
    QVERIFY(!copy.is_preset);
    QVERIFY(copy.exercise.start_position.has_value());  // the preset's rest start is kept
}

// verifies: RC-24 RC-43
void UiAppTests::exerciseBeyondTheSubjectsRangeIsRefused() {
    addSubjectWithElbowRange(fixture_.database(), "P-0042");
    ExercisesPage* page = fixture_.window().exercisesPage();
    page->refresh();
    fixture_.settle();
    newExercise(fixture_, QStringLiteral("wide elbow"));
    setSpin(fixture_, "elbowASpin", 100.0);
    setSpin(fixture_, "elbowBSpin", 52.0);
    setSpin(fixture_, "elbowOmegaSpin", 0.3);
    auto* subject = fixture_.find<QComboBox>(QStringLiteral("checkSubjectCombo"));
    subject->setCurrentIndex(subject->findData(QStringLiteral("P-0042")));

    auto* problems = fixture_.find<QLabel>(QStringLiteral("exerciseCheckProblems"));
    QVERIFY(problems->isVisible());
    QCOMPARE(problems->text(),
             QStringLiteral(
                 "• Elbow: the exercise reaches 152° but P-0042's allowed range ends at 130°."));
    auto* save = fixture_.find<QPushButton>(QStringLiteral("saveExerciseButton"));
    QVERIFY(!save->isEnabled());
    QVERIFY(!page->save());
    QVERIFY(fixture_.find<QLabel>(QStringLiteral("saveStatusLabel"))
                ->text()
                .contains(QStringLiteral("Not saved")));
    QCOMPARE(storedExercises(fixture_, "wide elbow"), 0);

    // Without a subject the device's range (138°) applies, and it is named as such.
    subject->setCurrentIndex(0);
    QCOMPARE(
        problems->text(),
        QStringLiteral("• Elbow: the exercise reaches 152° but the device's range ends at 138°."));

    subject->setCurrentIndex(subject->findData(QStringLiteral("P-0042")));
    setSpin(fixture_, "elbowBSpin", 20.0);  // 80° to 120°: inside
    QVERIFY(!problems->isVisible());
    QVERIFY(save->isEnabled());
    QVERIFY(page->save());
    fixture_.settle();
    QCOMPARE(storedExercises(fixture_, "wide elbow"), 1);
}

// verifies: RC-24 RC-43
void UiAppTests::speedLimitIsExplained() {
    newExercise(fixture_, QStringLiteral("fast shoulder"));
    setSpin(fixture_, "shoulderBSpin", 60.0);
    setSpin(fixture_, "shoulderOmegaSpin", 3.0);
    const QString text = fixture_.find<QLabel>(QStringLiteral("exerciseCheckProblems"))->text();
    QVERIFY2(text.startsWith(QStringLiteral("• Shoulder: the peak speed is 3.14 rad/s")),
             qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("speed limit of 2.00 rad/s")), qPrintable(text));
    QVERIFY(!text.contains(QStringLiteral("Elbow")));
    QVERIFY(!fixture_.window().exercisesPage()->save());
    QCOMPARE(storedExercises(fixture_, "fast shoulder"), 0);
}

void UiAppTests::previewDrawsBothJoints() {
    auto* preview = fixture_.find<TrajectoryPreview>(QStringLiteral("trajectoryPreview"));
    QVERIFY(preview != nullptr);
    fixture_.window().pages()->setCurrentWidget(fixture_.window().exercisesPage());
    preview->plot()->grab();  // paints
    QVERIFY(preview->plot()->lastDrawnPointCount(0, 0) > 10);
    QVERIFY(preview->plot()->lastDrawnPointCount(1, 0) > 10);

    // Every edit redraws it, the duration unchanged (the time axis the same): a new exercise
    // stands still at its centre, then swings 30 degrees each side once its amplitude is set.
    newExercise(fixture_, QStringLiteral("preview follows"));
    preview->plot()->grab();
    const auto still = preview->plot()->canvas(0).lastDrawnValueSpan(0);
    QVERIFY2(still.second - still.first < 0.5,
             qPrintable(QString::number(still.second - still.first)));
    setSpin(fixture_, "shoulderBSpin", 30.0);
    preview->plot()->grab();
    const auto swing = preview->plot()->canvas(0).lastDrawnValueSpan(0);
    QVERIFY2(swing.second - swing.first > 59.0,
             qPrintable(QString::number(swing.second - swing.first)));
    setSpin(fixture_, "shoulderBSpin", 15.0);
    preview->plot()->grab();
    const auto smaller = preview->plot()->canvas(0).lastDrawnValueSpan(0);
    QVERIFY2(std::abs(smaller.second - smaller.first - 30.0) < 1.0,
             qPrintable(QString::number(smaller.second - smaller.first)));
}

}  // namespace exo::ui::test
