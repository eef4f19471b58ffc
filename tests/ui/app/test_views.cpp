// The therapist's words and the engineer's view (issue 31, item 1): the plots each view shows,
// kept per user; the controllers named by what they do; an exercise's speed as its period.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>

#include "ui/app/exercises/exercises_page.h"
#include "ui/app/history/history_page.h"
#include "ui/app/history/history_plots.h"
#include "ui/app/session/session_page.h"
#include "ui/app/session/session_plots.h"
#include "ui/plot/plot_widget.h"
#include "ui_app_tests.h"

namespace exo::ui::test {
namespace {

int livePlots(UiAppFixture& f) {
    return f.window().sessionPage()->plots()->plotWidget()->canvasCount();
}

QAction* engineeringView(UiAppFixture& f) {
    auto* a = f.window().findChild<QAction*>(QStringLiteral("engineeringViewAction"));
    if (a == nullptr) qFatal("no engineeringViewAction");
    return a;
}

}  // namespace

void UiAppTests::theTherapistsViewIsTheDefaultAndTheEngineersIsKeptPerUser() {
    // The therapist's: angles, errors and torques (six plots); the torque as one line.
    QVERIFY(!engineeringView(fixture_)->isChecked());
    QCOMPARE(livePlots(fixture_), 6);
    PlotWidget* plots = fixture_.window().sessionPage()->plots()->plotWidget();
    QCOMPARE(plots->canvas(ShoulderTorque).seriesCount(), 1);
    QCOMPARE(plots->canvas(ShoulderError).title(), QStringLiteral("Shoulder tracking error"));

    // The engineer's: u_NN, u_SM, ||s|| and ||W_hat|| too.
    engineeringView(fixture_)->setChecked(true);
    QCOMPARE(livePlots(fixture_), 8);
    plots = fixture_.window().sessionPage()->plots()->plotWidget();
    QCOMPARE(plots->canvas(ShoulderTorque).seriesCount(), 3);

    // Another user starts in the therapist's view; the administrator's choice comes back.
    fixture_.addTherapist("bnoel", "Bruno Noël");
    fixture_.logIn("bnoel", kTherapistPassword);
    QVERIFY(!engineeringView(fixture_)->isChecked());
    QCOMPARE(livePlots(fixture_), 6);
    fixture_.logIn(kAdminName, kAdminPassword);
    QVERIFY(engineeringView(fixture_)->isChecked());
    QCOMPARE(livePlots(fixture_), 8);
}

void UiAppTests::controllersAreNamedByWhatTheyDo() {
    SessionPage* page = fixture_.window().sessionPage();
    auto* picker = page->findChild<QComboBox*>(QStringLiteral("sessionControllerPicker"));
    auto* info = page->findChild<QLabel*>(QStringLiteral("sessionControllerInfo"));
    QVERIFY(picker != nullptr && info != nullptr);
    picker->setCurrentIndex(picker->findData(QStringLiteral("nn-itsm")));
    QCOMPARE(picker->currentText(), QStringLiteral("Adaptive neural network (NN-ITSM)"));
    QVERIFY2(info->text().contains(QStringLiteral("Learns the patient's arm")) &&
                 info->text().contains(QStringLiteral("the default")),
             qPrintable(info->text()));
    picker->setCurrentIndex(picker->findData(QStringLiteral("pd")));
    QCOMPARE(picker->currentText(), QStringLiteral("Fixed gains (PD)"));
    QVERIFY2(info->text().contains(QStringLiteral("learns nothing")), qPrintable(info->text()));
    for (int i = 0; i < picker->count(); ++i) {
        QVERIFY2(!picker->itemData(i, Qt::ToolTipRole).toString().isEmpty(),
                 qPrintable(picker->itemText(i)));
    }
}

// The preset says what it is in the therapist's words; the paper it comes from is a tooltip.
void UiAppTests::thePresetsSourceIsATooltip() {
    fixture_.window().pages()->setCurrentWidget(fixture_.window().exercisesPage());
    QCOMPARE(fixture_.window().exercisesPage()->currentExerciseName(), QStringLiteral("paper"));
    auto* notes = fixture_.find<QLineEdit>(QStringLiteral("exerciseNotesEdit"));
    QVERIFY(notes != nullptr);
    QVERIFY2(!notes->text().isEmpty() && !notes->text().contains(QStringLiteral("Seed")) &&
                 !notes->text().contains(QStringLiteral("Jebri")),
             qPrintable(notes->text()));
    QVERIFY2(notes->toolTip().contains(QStringLiteral("Jebri")), qPrintable(notes->toolTip()));
}

void UiAppTests::theExerciseEditorGivesThePeriodInSeconds() {
    fixture_.window().pages()->setCurrentWidget(fixture_.window().exercisesPage());
    QTest::mouseClick(fixture_.find<QPushButton>(QStringLiteral("newExerciseButton")),
                      Qt::LeftButton);
    auto* omega = fixture_.find<QDoubleSpinBox>(QStringLiteral("shoulderOmegaSpin"));
    auto* period = fixture_.find<QLabel>(QStringLiteral("shoulderPeriodLabel"));
    QVERIFY(omega != nullptr && period != nullptr);
    omega->setValue(0.4);  // 2 pi / 0.4 = 15.7 s a cycle, 3.8 a minute
    QCOMPARE(period->text(), QStringLiteral("one cycle every 15.7 s (3.8 a minute)"));
    omega->setValue(0.0);
    QCOMPARE(period->text(), QStringLiteral("no motion (ω is 0)"));
}

}  // namespace exo::ui::test
