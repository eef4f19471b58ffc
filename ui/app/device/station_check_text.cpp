#include "ui/app/device/station_check_text.h"

#include <QLocale>

#include "core/math/types.h"

namespace exo::ui {
namespace {

QString ms(double seconds) { return QLocale().toString(seconds * 1e3, 'f', 0); }

QString jointWord(int joint) {
    return joint == 0 ? StationCheckText::tr("shoulder") : StationCheckText::tr("elbow");
}

}  // namespace

QString StationCheckText::advice(const RealtimeGrant& g) {
    const QString user = QString::fromStdString(g.user);
    const QString group = QString::fromLatin1(kRealtimeGroup);
    switch (g.advice) {
        case RealtimeAdvice::None:
            return QString();
        case RealtimeAdvice::InstallRule:
            return tr("ask the administrator to install the ExoRehab package (it adds the '%1' "
                      "group and its real-time rule) and to add the user '%2' to that group; then "
                      "log out of the computer and in again.")
                .arg(group, user);
        case RealtimeAdvice::JoinGroup:
            return tr("ask the administrator to add the user '%1' to the '%2' group (sudo "
                      "adduser %1 %2), then log out of the computer and in again.")
                .arg(user, group);
        case RealtimeAdvice::LogInAgain:
            return tr("the user '%1' was added to the '%2' group after this login: log out of "
                      "the computer and in again.")
                .arg(user, group);
        case RealtimeAdvice::LimitsNotApplied:
            return tr("the user '%1' is in the '%2' group but this login did not apply its "
                      "limits: start ExoRehab from the desktop's own login.")
                .arg(user, group);
    }
    return QString();
}

QString StationCheckText::realtime(const RealtimeGrant& g) {
    if (g.maxPriority() > 0) {
        return tr(
            "Real-time scheduling is in effect: the control loop runs ahead of the other "
            "programs on this computer.");
    }
    return tr("Real-time scheduling is NOT in effect: other programs may hold the control loop "
              "up and end a session early. To fix it, %1")
        .arg(advice(g));
}

QString StationCheckText::finding(const services::Finding& f) {
    using services::StationFinding;
    switch (f.code) {
        case StationFinding::LongGap:
            return tr("This computer held the control loop for %1 ms during the check, longer "
                      "than the %2 ms after which a session ends its exercise early: a session "
                      "may end early. Close other programs before the patient is strapped in.")
                .arg(ms(f.value), ms(f.limit));
        case StationFinding::Stall:
            return tr("This computer held the control loop for %1 ms during the check (a session "
                      "notes a warning above %2 ms): sessions will run, with timing warnings.")
                .arg(ms(f.value), ms(f.limit));
        case StationFinding::NoRealtime:
            return tr("Real-time scheduling is not in effect.");
        case StationFinding::MemoryNotLocked:
            return tr(
                "The control loop's memory is not locked in RAM (this login's limit is too "
                "low): a page fault may hold the loop up.");
        case StationFinding::CanMissing:
            return tr("The CAN interface %1 does not exist on this computer.")
                .arg(QString::fromStdString(f.text));
        case StationFinding::CanNotCan:
            return tr("The network interface %1 is not a CAN interface.")
                .arg(QString::fromStdString(f.text));
        case StationFinding::CanDown:
            return tr("The CAN interface %1 is down: bring it up at %2 bit/s.")
                .arg(QString::fromStdString(f.text), QLocale().toString(f.limit, 'f', 0));
        case StationFinding::CanErrorState:
            return tr("The CAN controller reports the state %1: check the cables and the "
                      "terminations.")
                .arg(QString::fromStdString(f.text));
        case StationFinding::BitrateMismatch:
            return tr("The CAN interface runs at %1 bit/s but the drives' configuration says %2 "
                      "bit/s.")
                .arg(QLocale().toString(f.value, 'f', 0), QLocale().toString(f.limit, 'f', 0));
        case StationFinding::CanInUse:
            return tr(
                "The CAN interface is in use by another ExoRehab program: the drives were "
                "not asked.");
        case StationFinding::DriveAbsent:
            return tr("The %1 drive did not answer.").arg(jointWord(f.joint));
    }
    return QString::fromStdString(services::findingText(f));
}

QStringList StationCheckText::findings(const std::vector<services::Finding>& list) {
    QStringList out;
    for (const services::Finding& f : list) out << finding(f);
    return out;
}

}  // namespace exo::ui
