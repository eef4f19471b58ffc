// Why a joint was not fitted, and why a session's impedance was not estimated, in English and
// in French (the translation the application embeds): worded from the code with its figures
// in the locale's digits; a row stored before the codes in its stored words.
#include <QApplication>
#include <QTest>

#include <QLabel>

#include "db/impedance_repository.h"
#include "services/report/impedance_trend.h"
#include "services/session/session_service.h"
#include "ui/app/session/session_summary_card.h"
#include "ui/app/window/translation.h"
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

    // The assessment's own face (issue 30): an interval of zero width (a noiseless simulation)
    // is not shown as an interval; a figure whose 95 % interval is wider than itself says so
    // ("not reliable", and rowsNotReliable: the card greys it); the rest angle, an angle, never.
    void aZeroWidthIntervalIsNoIntervalAndAWideOneIsNotReliable() {
        db::StoredJointImpedance j;
        j.fitted = true;
        j.stiffness = {10.8, 10.8, 10.8};          // zero width
        j.damping = {0.20, 0.05, 0.40};            // 0.35 wide: wider than 0.20
        j.rest_angle = {0.0001, -0.0002, 0.0003};  // wide, but an angle; below the digits
        j.reflex_gain = {0.50, 0.45, 0.55};        // narrow: reliable
        j.reflex_threshold = {1.00, 0.90, 1.10};
        const auto rows = ImpedanceText::figureRows(j);
        QCOMPARE(rows.size(), std::size_t{5});
        QCOMPARE(rows[0][1], QStringLiteral("10.80 N·m/rad (no interval: noiseless data)"));
        QVERIFY2(!rows[0][1].contains(QLatin1Char('[')), qPrintable(rows[0][1]));
        QCOMPARE(rows[1][1], QStringLiteral("0.200 [0.050, 0.400] N·m·s/rad, not reliable"));
        QVERIFY2(rows[1][2].endsWith(QStringLiteral(", not reliable")), qPrintable(rows[1][2]));
        // An interval whose ends read the same at the digits shown is not shown as "[0.000,
        // 0.000]", nor called noiseless, nor (an angle) not reliable.
        QCOMPARE(rows[2][1], QStringLiteral("0.000 rad (interval narrower than the digits shown)"));
        QVERIFY2(!rows[2][2].contains(QLatin1Char('[')), qPrintable(rows[2][2]));
        QCOMPARE(rows[3][1], QStringLiteral("0.500 [0.450, 0.550] N·m·s/rad"));
        const std::vector<bool> grey = ImpedanceText::rowsNotReliable(j);
        QCOMPARE(grey, (std::vector<bool>{false, true, false, false, false}));

        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const auto fr = ImpedanceText::figureRows(j);
        QCOMPARE(fr[0][1], QStringLiteral("10,80 N·m/rad (pas d'intervalle : données sans bruit)"));
        QVERIFY2(fr[1][1].startsWith(QStringLiteral("0,200 [0,050 ; 0,400]")),
                 qPrintable(fr[1][1]));
        QVERIFY2(fr[1][1].endsWith(QStringLiteral(", peu fiable")), qPrintable(fr[1][1]));
        QVERIFY2(!fr[3][1].contains(QStringLiteral("peu fiable")), qPrintable(fr[3][1]));
        QCOMPARE(fr[2][1],
                 QStringLiteral("0,000 rad (intervalle plus étroit que les chiffres affichés)"));
    }

    // A session too short for an RMS after the transient (a 5 s session stopped): the card
    // shows "—", as History does, never "0.00°"; its title says stopped.
    void aShortSessionsCardShowsNoRmsInEnglishAndFrench() {
        services::RecordedReport r;
        r.recorded.session_id = 3;
        r.recorded.status = db::SessionStatus::Stopped;
        r.session.summary.duration = 5.0;
        r.session.summary.rms_error_after_settle = Vec2::Zero();
        const auto texts = [&r] {
            SessionSummaryCard card;
            card.show(r);
            QStringList all;
            for (const QLabel* l : card.findChildren<QLabel*>()) all << l->text();
            return all.join(QLatin1Char('\n'));
        };
        const QString en = texts();
        QVERIFY2(en.contains(QStringLiteral("Session #3 stopped")), qPrintable(en));
        QVERIFY2(en.contains(QStringLiteral(
                     "RMS error after the transient: — (the exercise was 10 s or shorter)")),
                 qPrintable(en));
        QVERIFY2(!en.contains(QStringLiteral("0.00°")), qPrintable(en));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const QString fr = texts();
        QVERIFY2(fr.contains(QStringLiteral("Séance n° 3 arrêtée")), qPrintable(fr));
        QVERIFY2(fr.contains(QStringLiteral("Erreur RMS après le transitoire : —")),
                 qPrintable(fr));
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
