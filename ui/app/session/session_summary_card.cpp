#include "ui/app/session/session_summary_card.h"

#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "services/session/session_service.h"
#include "ui/app/common/units.h"
#include "ui/report/event_text.h"
#include "ui/report/session_text.h"

namespace exo::ui {

SessionSummaryCard::SessionSummaryCard(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("sessionSummaryCard"));
    setAccessibleName(tr("Session summary"));
    title_ = new QLabel(this);
    title_->setObjectName(QStringLiteral("sessionSummaryTitle"));
    title_->setAccessibleName(tr("Session result"));
    title_->setWordWrap(true);
    QFont f = title_->font();
    f.setPointSizeF(f.pointSizeF() * 1.5);
    f.setBold(true);
    title_->setFont(f);
    body_ = new QLabel(this);
    body_->setObjectName(QStringLiteral("sessionSummaryBody"));
    body_->setAccessibleName(tr("Session metrics"));
    body_->setWordWrap(true);
    body_->setTextFormat(Qt::PlainText);
    QFont b = body_->font();
    b.setPointSizeF(b.pointSizeF() * 1.2);
    body_->setFont(b);
    note_ = new QPlainTextEdit(this);
    note_->setObjectName(QStringLiteral("sessionNoteEdit"));
    note_->setAccessibleName(tr("Note on this session"));
    note_->setPlaceholderText(tr("How did the session go? (saved with the session)"));
    save_ = new QPushButton(tr("Save note"), this);
    save_->setObjectName(QStringLiteral("sessionSaveNoteButton"));
    save_->setAccessibleName(tr("Save note"));
    saved_ = new QLabel(this);
    saved_->setObjectName(QStringLiteral("sessionNoteSavedLabel"));
    saved_->setAccessibleName(tr("Note saved"));
    saved_->setWordWrap(true);
    again_ = new QPushButton(tr("New session"), this);
    again_->setObjectName(QStringLiteral("sessionNewButton"));
    again_->setAccessibleName(tr("New session"));
    again_->setMinimumHeight(44);

    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(title_);
    column->addWidget(body_);
    column->addWidget(new QLabel(tr("Note"), this));
    column->addWidget(note_, 1);
    column->addWidget(save_);
    column->addWidget(saved_);
    column->addStretch(0);
    column->addWidget(again_);
    connect(save_, &QPushButton::clicked, this,
            [this] { emit saveNoteRequested(session_id_, note_->toPlainText()); });
    connect(again_, &QPushButton::clicked, this, &SessionSummaryCard::newSessionRequested);
}

namespace {

QString title(db::SessionStatus status, std::int64_t id) {
    switch (status) {
        case db::SessionStatus::Completed:
            return SessionSummaryCard::tr("Session #%1 completed").arg(id);
        case db::SessionStatus::Stopped:
            return SessionSummaryCard::tr("Session #%1 stopped").arg(id);
        case db::SessionStatus::EndedEarly:
            return SessionSummaryCard::tr("Session #%1 ended early").arg(id);
        default:
            return SessionSummaryCard::tr("Session #%1 aborted").arg(id);
    }
}

}  // namespace

void SessionSummaryCard::show(const services::RecordedReport& r) {
    session_id_ = r.recorded.session_id;
    const db::SessionStatus status = r.recorded.status;
    const bool assessment = r.session.assessment;
    title_->setText(title(status, session_id_));
    const TrackingSummary& s = r.session.summary;
    const double peak = std::max(s.peak_abs_u[0], s.peak_abs_u[1]);
    QStringList lines;
    lines << tr("End: %1").arg(EventText::endReason(r.recorded.end_cause, r.recorded.end_reason));
    lines << tr("Exercise given: %1")
                 .arg(SessionText::exerciseTime(std::optional(r.session.exercise)));
    // An RMS "after the transient" needs an exercise longer than its 10 s (History says "—").
    lines << (s.duration > 10.0
                  ? tr("RMS error after the transient: shoulder %1°, elbow %2°")
                        .arg(formatNumber(toDegrees(s.rms_error_after_settle[0]), 2),
                             formatNumber(toDegrees(s.rms_error_after_settle[1]), 2))
                  : tr("RMS error after the transient: — (the exercise was 10 s or shorter)"));
    lines << tr("Peak torque: %1 N m").arg(formatNumber(peak, 1));
    if (!assessment) {
        lines << (s.last_time_s_at_or_above_delta >= 0.0
                      ? tr("Time to the sliding surface: %1 s")
                            .arg(formatNumber(s.last_time_s_at_or_above_delta, 1))
                      : tr("Time to the sliding surface: at once (||s|| stayed below delta)"));
    }
    const auto& w = r.recorded.initial_weights;
    if (!assessment) {
        lines << (w ? tr("Warm start: learned weights version %1 from session #%2")
                          .arg(w->version)
                          .arg(w->session_id ? QString::number(*w->session_id) : tr("unknown"))
                    : tr("Warm start: no (started from scratch)"));
    }
    if (w && !w->fromFinishedSession()) {
        lines << tr("  (chosen on purpose: that session was %1, it did not complete)")
                     .arg(w->session_status ? SessionText::status(*w->session_status)
                                            : tr("unknown"));
    }
    const db::ServerLoss& loss = r.recorded.server_loss;
    if (loss.lost) {
        // It went on without the server: what happened, and where its record is now.
        // Before t = 0 the arm was still being brought to the exercise's start.
        lines << (loss.at_t < 0.0
                      ? tr("The clinic server went away before the exercise began; the session "
                           "went on, recorded on this station.")
                      : tr("The clinic server went away %1 s into the session; the session went "
                           "on, recorded on this station.")
                            .arg(formatNumber(loss.at_t, 1)));
        if (loss.back) {
            lines << (loss.relocked
                          ? tr("The server was back %1 s in; this station held the subject "
                               "again from then on.")
                                .arg(formatNumber(loss.back_at_t, 1))
                          : tr("The server was back %1 s in, but the subject could not be held "
                               "again: %2")
                                .arg(formatNumber(loss.back_at_t, 1),
                                     QString::fromStdString(loss.relock_refused)));
        }
        if (r.recorded.rescue_imported) {
            lines << tr("Its whole record went into the server afterwards: nothing was lost.");
            if (r.recorded.rescue_imported->weights_version) {
                lines << tr("Learned weights saved as version %1")
                             .arg(*r.recorded.rescue_imported->weights_version);
            }
        } else {
            lines << tr("Its record waits on this station and goes into the server by itself "
                        "when the server is back (%1).")
                         .arg(QString::fromStdString(r.recorded.rescue_not_imported));
        }
    }
    if (r.recorded.saved_weights && status == db::SessionStatus::Completed) {
        lines << tr("Learned weights saved as version %1").arg(r.recorded.saved_weights->version);
    } else if (r.recorded.saved_weights && status == db::SessionStatus::Stopped) {
        lines << tr("Learned weights saved as version %1, offered next time as those of a "
                    "stopped session")
                     .arg(r.recorded.saved_weights->version);
    } else if (r.recorded.saved_weights) {
        lines << tr("Learned weights kept as version %1, not offered next time: the session "
                    "did not complete")
                     .arg(r.recorded.saved_weights->version);
    } else if (!r.recorded.weights_not_saved.empty()) {
        lines << tr("Learned weights not saved: %1")
                     .arg(QString::fromStdString(r.recorded.weights_not_saved));
    }
    if (!r.recorded.close_error.empty()) {
        // It ran: what happened to its record, and where what it learned is kept.
        lines << tr("The session ran but its record could not be closed in the database: %1")
                     .arg(QString::fromStdString(r.recorded.close_error));
        lines << (r.recorded.rescue_path.empty()
                      ? tr("Nothing of its end could be kept: ask the administrator to check the "
                           "disk.")
                      : tr("Its end, its log and the learned weights are kept in %1 (the "
                           "administrator brings them back with: exorehab-cli db import-rescue).")
                            .arg(QString::fromStdString(r.recorded.rescue_path)));
    }
    body_->setText(lines.join(QLatin1Char('\n')));
    note_->clear();
    note_->setEnabled(true);
    save_->setEnabled(true);
    saved_->clear();
}

void SessionSummaryCard::showError(const QString& error) {
    session_id_ = 0;
    title_->setText(tr("The session could not start"));
    body_->setText(error);
    note_->setEnabled(false);
    save_->setEnabled(false);
    saved_->clear();
}

void SessionSummaryCard::clear() {
    session_id_ = 0;
    title_->clear();
    body_->clear();
    note_->clear();
    saved_->clear();
}

QString SessionSummaryCard::noteText() const { return note_->toPlainText(); }

void SessionSummaryCard::setSaveResult(const QString& text) { saved_->setText(text); }

}  // namespace exo::ui
