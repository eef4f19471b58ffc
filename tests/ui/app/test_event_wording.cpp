// The words of events, session ends, drive states and times, in English and in French
// (the translation the application embeds), without running a session.
#include <QApplication>
#include <QDateTime>
#include <QListWidget>
#include <QLocale>
#include <QTest>

#include "core/runtime/session_types.h"
#include "db/telemetry_log.h"
#include "services/session/event_lines.h"
#include "services/session/live_feed.h"
#include "ui/app/session/drive_state_text.h"
#include "ui/app/session/session_event_list.h"
#include "ui/app/window/translation.h"
#include "ui/report/event_text.h"
#include "ui/report/session_text.h"

namespace exo::ui::test {
namespace {

db::StoredEvent stored(double t, EventCode code, double v1 = 0.0, double v2 = 0.0,
                       std::optional<int> joint = std::nullopt) {
    db::StoredEvent e;
    e.t = t;
    e.code = static_cast<int>(code);
    e.code_name = toString(code);
    e.joint = joint;
    e.value1 = v1;
    e.value2 = v2;
    e.message = "the English message of core";
    return e;
}

db::StoredEvent transition(double t, SessionState from, SessionState to) {
    return stored(t, EventCode::StateChanged, static_cast<double>(from), static_cast<double>(to));
}

// A session with an approach, a pause and its resume, two stalls in a row, a long control
// gap and an emergency stop.
std::vector<db::StoredEvent> session() {
    using S = SessionState;
    return {transition(-3.0, S::Idle, S::Preparing),
            transition(-3.0, S::Preparing, S::Approaching),
            transition(0.0, S::Approaching, S::Running),
            transition(2.0, S::Running, S::Pausing),
            transition(2.4, S::Pausing, S::Paused),
            transition(4.0, S::Paused, S::Running),
            stored(5.0, EventCode::ControlStall, 0.021, 0.015),
            stored(5.5, EventCode::ControlStall, 0.034, 0.015),
            stored(6.0, EventCode::ControlGap, 0.06, 0.05),
            transition(6.0, S::Running, S::Stopping),
            stored(7.091, EventCode::EmergencyStop),
            stored(7.091, EventCode::SafeStateReached),
            transition(7.091, S::Stopping, S::Aborted)};
}

QStringList words(const std::vector<db::StoredEvent>& events) {
    QStringList out;
    const auto time = [](const std::optional<EventTime>&, double t) {
        return QLocale().toString(t, 'f', 1);
    };
    for (const services::EventLine& line : services::eventLines(events)) {
        const QString text = EventText::line(line, time);
        if (!text.isEmpty()) out << text;
    }
    return out;
}

}  // namespace

class EventWordingTests : public QObject {
    Q_OBJECT
  private slots:
    void cleanup() { installTranslation(*qApp, QStringLiteral("en")); }

    // verifies: RC-43
    void eventsReadAsATherapistSpeaks() {
        const QStringList en = words(session());
        const QStringList expected_en = {
            QStringLiteral("Moving the arm to the start position"),
            QStringLiteral("Exercise started"),
            QStringLiteral("Paused"),
            QStringLiteral("Resumed"),
            QStringLiteral("2 stalls of the control loop from 5.0 to 5.5, the longest 34 ms: "
                           "the computer was busy; close other programs, and run the station "
                           "check on the Device page to see whether real-time scheduling is in "
                           "effect"),
            QStringLiteral("The control loop was held for 60 ms (limit 50 ms)"),
            QStringLiteral("Exercise finished: returning to rest"),
            QStringLiteral("Emergency stop"),
            QStringLiteral("Safe state: no current, amplifiers off, brakes on")};
        QCOMPARE(en, expected_en);

        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const QStringList fr = words(session());
        const QStringList expected_fr = {
            QStringLiteral("Déplacement du bras vers la position de départ"),
            QStringLiteral("Exercice commencé"),
            QStringLiteral("En pause"),
            QStringLiteral("Reprise"),
            QStringLiteral("2 blocages de la boucle de commande de 5,0 à 5,5, le plus long 34 ms : "
                           "l'ordinateur était occupé ; fermez les autres programmes et lancez la "
                           "vérification du poste (page Appareil) pour savoir si l'ordonnancement "
                           "temps réel est en vigueur"),
            QStringLiteral("La boucle de commande a été bloquée 60 ms (limite 50 ms)"),
            QStringLiteral("Exercice terminé : retour au repos"),
            QStringLiteral("Arrêt d'urgence"),
            QStringLiteral("État sûr : courant nul, amplificateurs coupés, freins serrés")};
        QCOMPARE(fr, expected_fr);
    }

    // Qt's own words come in French too (qtbase_fr, Debian's qt6-translations-l10n): the
    // export's file dialog and the standard buttons are not left in English.
    void qtsOwnWordsAreInFrench() {
        QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Cancel"));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"),
                 QStringLiteral("Annuler"));
        QCOMPARE(QCoreApplication::translate("QFileDialog", "Look in:"),
                 QStringLiteral("Voir dans :"));
        installTranslation(*qApp, QStringLiteral("en"));
        QCOMPARE(QCoreApplication::translate("QFileDialog", "Look in:"),
                 QStringLiteral("Look in:"));
    }

    // verifies: RC-43
    void jointEventsNameTheJointInDegrees() {
        const db::StoredEvent limit = stored(3.5, EventCode::PositionLimit, 1.9, 1.8, 1);
        QCOMPARE(EventText::event(limit),
                 QStringLiteral("Elbow beyond its range of motion: 108.9° (limit 103.1°)"));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(EventText::event(limit),
                 QStringLiteral("Coude au-delà de son amplitude : 108,9° (limite 103,1°)"));
    }

    // From the code when the row has one; the stored text (an older row) as it is.
    // verifies: RC-43
    void endReasonsFromTheirCodeOrAsStored() {
        db::EndCause estop(db::EndCode::SafeState);
        estop.event_code = static_cast<int>(EventCode::EmergencyStop);
        estop.t = 7.091;
        const std::optional<std::string> text =
            std::string("emergency_stop at t = 7.091 s: emergency stop");
        // Told by the exercise's clock, as the state bar and the event list tell it.
        QCOMPARE(EventText::endReason(estop, text),
                 QStringLiteral("Emergency stop (at 00:07.0): safe state"));
        QCOMPARE(EventText::endReason(db::EndCause(db::EndCode::Completed), text),
                 QStringLiteral("Completed"));
        QCOMPARE(EventText::endReason(std::nullopt, text), QString::fromStdString(*text));
        QCOMPARE(EventText::endReason(std::nullopt, std::nullopt), QString());

        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(EventText::endReason(estop, text),
                 QStringLiteral("Arrêt d'urgence (à 00:07,0) : état sûr"));
        db::EndCause gap(db::EndCode::EndedEarly);
        gap.event_code = static_cast<int>(EventCode::ControlGap);
        gap.t = 6.0;
        gap.value1 = 0.06;
        gap.value2 = 0.05;
        QCOMPARE(EventText::endReason(gap, text),
                 QStringLiteral("Fin anticipée : La boucle de commande a été bloquée 60 ms "
                                "(limite 50 ms) (à 00:06,0) ; le bras a été ramené au repos"));
        QCOMPARE(EventText::endReason(std::nullopt, text), QString::fromStdString(*text));
    }

    void driveStatesInFrench() {
        const std::uint16_t enabled = 0x0027, fault = 0x0008;
        QCOMPARE(DriveStateText::drives({enabled, fault}),
                 QStringLiteral("shoulder: enabled · elbow: FAULT"));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(DriveStateText::state(enabled), QStringLiteral("actif"));
        QCOMPARE(DriveStateText::drives({enabled, fault}),
                 QStringLiteral("épaule : actif · coude : DÉFAUT"));
    }

    // The warm-start label's time: local, in the locale's words, never the stored UTC text.
    void timesInTheLocalesFormat() {
        const std::string iso = "2026-12-17T10:28:47.052Z";
        const QDateTime local =
            QDateTime::fromString(QString::fromStdString(iso), Qt::ISODateWithMs).toLocalTime();
        const QString hm = QLocale().toString(local.time(), QLocale::ShortFormat);
        QCOMPARE(SessionText::localTimeInWords(iso),
                 QStringLiteral("%1 Dec 2026, %2").arg(local.date().day()).arg(hm));
        QCOMPARE(SessionText::localTime(iso), QLocale().toString(local, QLocale::ShortFormat));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(SessionText::localTimeInWords(iso),
                 QStringLiteral("%1 déc. 2026, %2")
                     .arg(local.date().day())
                     .arg(local.time().toString(QStringLiteral("HH:mm"))));
        QCOMPARE(SessionText::localTime(iso), local.toString(QStringLiteral("dd/MM/yyyy HH:mm")));
        QCOMPARE(SessionText::localTime("not a time"), QStringLiteral("not a time"));
    }

    // The live display's drops: one warning line, updated as they grow, past the events.
    void liveFeedDropsShowAsOneWarning() {
        services::LiveFeed feed(8, 8);
        for (std::uint64_t k = 0; k < 20; ++k) {
            TelemetrySample s;
            s.cycle = k;
            feed.onSample(s);
        }
        QVERIFY(feed.droppedSamples() > 0);
        QListWidget list;
        SessionEventList events(&list);
        SessionEvent start;
        start.code = EventCode::StateChanged;
        start.values = {static_cast<double>(SessionState::Approaching),
                        static_cast<double>(SessionState::Running)};
        events.add({start, {}});
        events.setDisplayDrops(0, 0.5);
        QCOMPARE(list.count(), 1);
        events.setDisplayDrops(feed.droppedSamples(), 2.0);
        QCOMPARE(list.count(), 2);
        QCOMPARE(list.item(1)->text(),
                 QStringLiteral("00:02.0   The display skipped %1 samples; the recording is "
                                "complete")
                     .arg(feed.droppedSamples()));
        events.setDisplayDrops(1, 3.0);
        QCOMPARE(list.count(), 2);
        QCOMPARE(list.item(1)->text(),
                 QStringLiteral("00:03.0   The display skipped 1 sample; the recording is "
                                "complete"));
        // An internal step (the hold a pause slows to) adds no line; the emergency stop does,
        // below the warning, at its exercise clock.
        SessionEvent held = start;
        held.values = {static_cast<double>(SessionState::Pausing),
                       static_cast<double>(SessionState::Paused)};
        events.add({held, {}});
        SessionEvent estop;
        estop.t = 5.5;
        estop.code = EventCode::EmergencyStop;
        events.add({estop, EventTime{4.0, ClockPhase::Exercise, 0.0}});
        QCOMPARE(list.count(), 3);
        QCOMPARE(list.item(2)->text(), QStringLiteral("00:04.0   Emergency stop"));
    }
};

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::EventWordingTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_event_wording.moc"
