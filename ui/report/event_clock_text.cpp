#include "ui/report/event_clock_text.h"

#include <cmath>

#include <QLocale>

namespace exo::ui {

QString EventClockText::clock(double t) {
    const long tenths = static_cast<long>(std::abs(t) * 10.0 + 1e-6);
    return QStringLiteral("%1%2:%3%4%5")
        .arg(t < 0.0 && tenths > 0 ? QStringLiteral("-") : QString())
        .arg(tenths / 600, 2, 10, QLatin1Char('0'))
        .arg((tenths / 10) % 60, 2, 10, QLatin1Char('0'))
        .arg(QLocale().decimalPoint())
        .arg(tenths % 10);
}

QString EventClockText::phase(ClockPhase phase) {
    switch (phase) {
        case ClockPhase::Exercise:
            return {};
        case ClockPhase::Approach:
            return tr("approach", "the move to the start position, before its elapsed time");
        case ClockPhase::Hold:
            return tr("pause", "a pause, before its elapsed time");
        case ClockPhase::Return:
            return tr("return", "the return to rest, before its elapsed time");
    }
    return {};
}

QString EventClockText::at(const std::optional<EventTime>& time, double t) {
    if (!time) return clock(t);
    if (time->phase == ClockPhase::Exercise) return clock(time->tau);
    return tr("%1 %2", "a phase and the time since it began")
        .arg(phase(time->phase), clock(time->phase_elapsed));
}

}  // namespace exo::ui
