// Why a joint was not fitted, and why a session's impedance was not estimated, in English and
// in French (the translation the application embeds): worded from the code with its figures
// in the locale's digits; a row stored before the codes in its stored words.
#include <QApplication>
#include <QTest>

#include "db/impedance_repository.h"
#include "services/report/impedance_trend.h"
#include "ui/app/translation.h"
#include "ui/report/impedance_text.h"
#include "ui/report/impedance_trend_plot.h"

namespace exo::ui::test {
namespace {

db::StoredJointImpedance notFitted(db::NotFittedCode code, int joint, double measured = 0.0,
                                   double needed = 0.0) {
    db::StoredJointImpedance j;
    j.reason = {code, joint, measured, needed};
    j.why_not = "the estimator's English words";
    return j;
}

}  // namespace

class ImpedanceWordingTests : public QObject {
    Q_OBJECT
  private slots:
    void cleanup() { installTranslation(*qApp, QStringLiteral("en")); }

    // verifies: RC-42
    void eachReasonInEnglishWithItsFigures() {
        using db::NotFittedCode;
        QCOMPARE(ImpedanceText::notFitted(notFitted(NotFittedCode::TooSlow, 1, 0.0314, 0.05)),
                 QStringLiteral("Could not be fitted: too slow: the elbow never moved faster "
                                "than 0.031 rad/s (a fit needs more than 0.05 rad/s)"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::TooShort, 0, 4.24, 10.0)),
                 QStringLiteral("too short: the shoulder moved for 4.2 s (a fit needs at least "
                                "10 s of motion)"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::TooSmallRange, 1, 0.1234, 0.2)),
                 QStringLiteral("too small a range: the elbow moved through 0.123 rad (a fit "
                                "needs at least 0.2 rad)"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::NoSamples, 0)),
                 QStringLiteral("no samples of the shoulder while the session ran"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::NoResult, 0)),
                 QStringLiteral("the fit gave no result"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::EstimateFailed, 0)),
                 QStringLiteral("the estimate failed (its log could not be read or fitted)"));
    }

    void eachReasonInFrenchWithTheLocalesDigits() {
        using db::NotFittedCode;
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(ImpedanceText::notFitted(notFitted(NotFittedCode::TooSlow, 1, 0.0314, 0.05)),
                 QStringLiteral("Ajustement impossible : trop lent : le coude n'a jamais "
                                "dépassé 0,031 rad/s (un ajustement demande plus de 0,05 "
                                "rad/s)"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::TooShort, 0, 4.24, 10.0)),
                 QStringLiteral("trop court : l'épaule n'a bougé que 4,2 s (un ajustement "
                                "demande au moins 10 s de mouvement)"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::TooSmallRange, 1, 0.1234, 0.2)),
                 QStringLiteral("amplitude trop faible : le coude n'a parcouru que 0,123 rad "
                                "(un ajustement demande au moins 0,2 rad)"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::NoSamples, 0)),
                 QStringLiteral("aucun échantillon pendant la séance pour l'épaule"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::NoResult, 1)),
                 QStringLiteral("l'ajustement n'a donné aucun résultat"));
        QCOMPARE(ImpedanceText::reason(notFitted(NotFittedCode::EstimateFailed, 1)),
                 QStringLiteral("l'estimation a échoué (son enregistrement n'a pu être lu ou "
                                "ajusté)"));
    }

    // A row of schema 8 has only its English words: they are shown as stored, in any language.
    void aTextOnlyRowShowsItsStoredWords() {
        const db::StoredJointImpedance old = notFitted(db::NotFittedCode::TextOnly, 1);
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(ImpedanceText::notFitted(old),
                 QStringLiteral("Ajustement impossible : the estimator's English words"));
    }

    void whyASessionWasNotEstimated() {
        using services::NotEstimatedCode;
        QCOMPARE(ImpedanceText::notEstimated({NotEstimatedCode::NotCompleted, {}}),
                 QStringLiteral("only completed sessions are fitted"));
        QCOMPARE(ImpedanceText::notEstimated({NotEstimatedCode::None, {}}), QString());
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(ImpedanceText::notEstimated({NotEstimatedCode::NotCompleted, {}}),
                 QStringLiteral("seules les séances terminées sont ajustées"));
        QCOMPARE(ImpedanceText::notEstimated({NotEstimatedCode::FileMoved, {}}),
                 QStringLiteral("le fichier de la base de données a été supprimé ou remplacé "
                                "pendant la séance"));
        QCOMPARE(ImpedanceText::notEstimated({NotEstimatedCode::StoreFailed, "disk full"}),
                 QStringLiteral("l'estimation n'a pu être enregistrée dans la base de données"));
    }

    // The Subjects page's trend says how many sessions a joint was not fitted in, and why the
    // latest was not.
    void theTrendSummaryGivesTheLatestReason() {
        db::ImpedanceHistoryEntry e;
        e.session_id = 1;
        e.started_at = "2026-12-01T09:00:00.000Z";
        e.impedance.joints[0] = notFitted(db::NotFittedCode::TooShort, 0, 4.24, 10.0);
        e.impedance.joints[1] = notFitted(db::NotFittedCode::TooSlow, 1, 0.0314, 0.05);
        const report::ImpedanceTrend trend = report::impedanceTrend({e});
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const QString summary = impedanceTrendSummary(trend);
        QVERIFY2(summary.contains(QStringLiteral(
                     "Coude : séances non ajustées : 1 sur 1, non tracées ; la dernière : trop "
                     "lent : le coude n'a jamais dépassé 0,031 rad/s")),
                 qPrintable(summary));
        QVERIFY2(summary.contains(QStringLiteral("Épaule : séances non ajustées : 1 sur 1")),
                 qPrintable(summary));
    }
};

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::ImpedanceWordingTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_impedance_wording.moc"
