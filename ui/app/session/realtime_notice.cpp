#include "ui/app/session/realtime_notice.h"

#include "core/runtime/realtime_grant.h"
#include "ui/app/device/station_check_text.h"

namespace exo::ui {

RealtimeNotice::RealtimeNotice(QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("sessionRealtimeNotice"));
    setWordWrap(true);
    setTextFormat(Qt::PlainText);
    refresh();
}

void RealtimeNotice::refresh() {
    const RealtimeGrant grant = queryRealtimeGrant();
    in_effect_ = grant.maxPriority() > 0;
    setText(StationCheckText::realtime(grant));
    // A box of its own, before Start: green when in effect, amber (and bold) when not.
    setStyleSheet(in_effect_
                      ? QStringLiteral("QLabel { color: #245a24; background: #eef6ee; border: 1px "
                                       "solid #8fbf8f; border-radius: 3px; padding: 6px; }")
                      : QStringLiteral("QLabel { color: #6b4500; background: #fff4dc; border: 1px "
                                       "solid #d89a2b; border-radius: 3px; padding: 6px; "
                                       "font-weight: bold; }"));
}

void RealtimeNotice::showEvent(QShowEvent* event) {
    QLabel::showEvent(event);
    refresh();
}

}  // namespace exo::ui
