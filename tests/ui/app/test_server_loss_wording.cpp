#include <QApplication>
#include <QLabel>
#include <QTest>

#include "services/session/session_service.h"
#include "ui/app/session/session_summary_card.h"
#include "ui/app/window/translation.h"

// What the Session page's summary says of a session whose clinic server went away while it
// ran (issue 28 item 5): that it went on, whether the server came back and the subject was
// held again, and where its record is, in English and French.
namespace exo::ui::test {

class ServerLossWordingTests : public QObject {
    Q_OBJECT
  private slots:
    void cleanup() { installTranslation(*qApp, QStringLiteral("en")); }

    void aSessionBroughtBackSaysNothingWasLost() {
        services::RecordedReport r = lostAt(3.2);
        r.recorded.server_loss.back = true;
        r.recorded.server_loss.back_at_t = 9.4;
        r.recorded.server_loss.relocked = true;
        db::RescueImport imported;
        imported.closed_in_place = true;
        imported.weights_version = 4;
        r.recorded.rescue_imported = imported;
        const QString en = cardText(r);
        QVERIFY2(en.contains(QStringLiteral("The clinic server went away 3.2 s into the session; "
                                            "the session went on, recorded on this station.")),
                 qPrintable(en));
        QVERIFY2(en.contains(QStringLiteral("The server was back 9.4 s in; this station held the "
                                            "subject again from then on.")),
                 qPrintable(en));
        QVERIFY2(en.contains(QStringLiteral(
                     "Its whole record went into the server afterwards: nothing was lost.")),
                 qPrintable(en));
        QVERIFY2(en.contains(QStringLiteral("Learned weights saved as version 4")), qPrintable(en));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const QString fr = cardText(r);
        QVERIFY2(fr.contains(QStringLiteral("Le serveur de la clinique a été perdu à 3,2 s de "
                                            "séance ; la séance a continué")),
                 qPrintable(fr));
        QVERIFY2(fr.contains(QStringLiteral("rien n'a été perdu")), qPrintable(fr));
    }

    void aSessionStillOnTheStationSaysWhereAndWhy() {
        services::RecordedReport r = lostAt(1.0);
        r.recorded.server_loss.back = true;
        r.recorded.server_loss.back_at_t = 4.0;
        r.recorded.server_loss.relock_refused = "subject S2 is in a session on station 'room-2'";
        r.recorded.rescue_not_imported = "the server is still away";
        const QString en = cardText(r);
        QVERIFY2(en.contains(QStringLiteral("but the subject could not be held again: subject S2 "
                                            "is in a session on station 'room-2'")),
                 qPrintable(en));
        QVERIFY2(en.contains(QStringLiteral("Its record waits on this station and goes into the "
                                            "server by itself when the server is back (the "
                                            "server is still away).")),
                 qPrintable(en));
        QVERIFY2(!en.contains(QStringLiteral("nothing was lost")), qPrintable(en));
        // Lost while the arm was still brought to the start: no negative time on the card.
        r.recorded.server_loss.at_t = -0.9;
        const QString before = cardText(r);
        QVERIFY2(before.contains(QStringLiteral("The clinic server went away before the exercise "
                                                "began; the session went on")),
                 qPrintable(before));
    }

  private:
    static services::RecordedReport lostAt(double t) {
        services::RecordedReport r;
        r.recorded.session_id = 7;
        r.recorded.status = db::SessionStatus::Completed;
        r.session.summary.duration = 20.0;
        r.recorded.server_loss.lost = true;
        r.recorded.server_loss.at_t = t;
        r.recorded.rescue_path = "/tmp/x.rescue-7.sqlite";
        return r;
    }
    static QString cardText(const services::RecordedReport& r) {
        SessionSummaryCard card;
        card.show(r);
        QStringList all;
        for (const QLabel* l : card.findChildren<QLabel*>()) all << l->text();
        return all.join(QLatin1Char('\n'));
    }
};

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    exo::ui::installTranslation(app, QStringLiteral("en"));
    exo::ui::test::ServerLossWordingTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_server_loss_wording.moc"
