#pragma once
// Qt Test tests of ui/app, driving the real widgets (found by objectName) over a real
// database file in a temporary HOME, on the offscreen platform.
#include <QObject>

#include "ui_app_fixture.h"

namespace exo::ui::test {

class UiAppTests : public QObject {
    Q_OBJECT
  private slots:
    void init() { fixture_.setUp(); }
    void cleanup() { fixture_.tearDown(); }

    // test_subjects_page.cpp
    void aFirstStartSaysHowToAddASubject();
    void subjectCreatedThroughTheForm();
    void heightOutOfRangeIsShownNextToTheField();
    void everyFaultyFieldHasItsOwnMessage();
    void theFormHoldsStillAndItsMessagesFollowTheTyping();
    void editAndArchiveASubject();
    void searchFiltersTheTable();
    void weightsOfAnUnfinishedSessionAreMarked();

    // test_exercises_page.cpp
    void presetIsReadOnlyAndCanBeDuplicated();
    void exerciseBeyondTheSubjectsRangeIsRefused();
    void speedLimitIsExplained();
    void previewDrawsBothJoints();

    // test_main_window.cpp
    void sessionAndHistoryPagesExist();
    void headerNamesSubjectAndExercise();
    void lastChoicesAreKeptInSettings();
    void closingDuringASessionAsksFirst();
    void frenchLocaleShowsFrenchLabels();
    void quitIsCtrlQAndAsksDuringASession();
    void aboutGivesTheVersionTheLicencesAndTheSoup();
    void theManualOpensFromHelp();
    void devicePageShowsTheRecordAndChecksTheStation();

    // test_history_page.cpp
    void historyListsSessionsWithMetricsAndFilters();
    void historyOpensASessionsPlotsAndExportsIt();
    void historyWritesThePdfReports();

    // test_edit_path.cpp
    void saveWaitsForALockedFileWithoutFreezing();
    void subjectEditIsUndoneAndRedone();
    void exerciseCreationIsUndoneAndRedone();
    void duplicateCodeAndNameLandOnTheirFields();
    void fieldErrorsAreWordedInFrench();
    void rampInTooShortSaysHowLong();
    void theClosedPageReopens();
    void aSessionsEndRefreshesTheLists();
    void theLibraryShowsWholeNames();

    // test_views.cpp
    void theTherapistsViewIsTheDefaultAndTheEngineersIsKeptPerUser();
    void controllersAreNamedByWhatTheyDo();
    void theExerciseEditorGivesThePeriodInSeconds();
    void thePresetsSourceIsATooltip();

  private:
    UiAppFixture fixture_;
};

}  // namespace exo::ui::test
