#include "ui/app/session/session_page.h"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "core/config/controller_factory.h"
#include "db/session_repository.h"
#include "services/impedance/stored_assessment.h"
#include "services/records/session_records.h"
#include "services/session/session_service.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/database_reads.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/scroll_column.h"
#include "ui/app/impedance/impedance_result_card.h"
#include "ui/app/session/approach_estimate.h"
#include "ui/app/session/assessment_choice.h"
#include "ui/app/session/drive_state_text.h"
#include "ui/app/session/estop_button.h"
#include "ui/app/session/realtime_notice.h"
#include "ui/app/session/server_notice.h"
#include "ui/app/session/session_controls.h"
#include "ui/app/session/session_event_list.h"
#include "ui/app/session/session_plots.h"
#include "ui/app/session/session_readout.h"
#include "ui/app/session/session_state_bar.h"
#include "ui/app/session/session_summary_card.h"
#include "ui/app/session/session_worker.h"
#include "ui/app/session/window_freeze.h"
#include "ui/report/event_text.h"
#include "ui/report/impedance_text.h"
#include "ui/report/session_text.h"

namespace exo::ui {

SessionPage::SessionPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("sessionPage"));
    setAccessibleName(tr("Session"));
    worker_ = new SessionWorker(this);
    bar_ = new SessionStateBar(this);
    readout_ = makeReadoutLabel(this);
    controls_ = new SessionControls(this);
    summary_ = new SessionSummaryCard(this);
    left_ = new QStackedWidget(this);
    left_->setObjectName(QStringLiteral("sessionLeftColumn"));
    left_->addWidget(controls_);
    left_->addWidget(summary_);

    // Never greyed, never moved: outside the stacked column, enabled at all times.
    estop_ = makeEmergencyStopButton(QStringLiteral("sessionEmergencyStopButton"), this);
    // Escape and F12 are the window's (MainWindow), so that they work from every page.
    connect(estop_, &QPushButton::clicked, this, &SessionPage::emergencyStop);

    plots_ = new SessionPlots(this);
    events_ = new QListWidget(this);
    events_->setObjectName(QStringLiteral("sessionEventList"));
    events_->setAccessibleName(tr("Safety and session events"));
    events_->setMaximumHeight(100);
    event_lines_ = std::make_unique<SessionEventList>(events_);

    // The window fits a 1366x768 screen in every state: what may grow (the summary, an
    // assessment's result card) scrolls inside its column; the state bar and the emergency
    // stop stay outside the scrolling, always in view. Before Start: whether real-time
    // scheduling is in effect for this login, and what to do.
    realtime_ = new RealtimeNotice(this);
    server_notice_ = new ServerNotice(context_.worker.serverChanges(), this);
    auto* left_column = new QVBoxLayout;
    left_column->addWidget(server_notice_);
    left_column->addWidget(realtime_);
    left_column->addWidget(scrollColumn(left_, QStringLiteral("sessionLeftScroll"), this), 1);
    left_column->addWidget(estop_);
    auto* left_box = new QWidget(this);
    left_box->setLayout(left_column);
    left_box->setFixedWidth(380);
    impedance_card_ = new ImpedanceResultCard(this);  // an assessment's result, once it ended
    auto* right_box = new QWidget(this);
    auto* right = new QVBoxLayout(right_box);
    right->setContentsMargins(0, 0, 0, 0);
    right->addWidget(impedance_card_);
    right->addWidget(plots_, 1);
    right->addWidget(new QLabel(tr("Events"), this));
    right->addWidget(events_);
    auto* body = new QHBoxLayout;
    body->addWidget(left_box);
    body->addWidget(scrollColumn(right_box, QStringLiteral("sessionRightScroll"), this), 1);
    auto* page = new QVBoxLayout(this);
    page->addWidget(bar_);
    page->addWidget(readout_);
    page->addLayout(body, 1);

    timer_ = new QTimer(this);
    timer_->setInterval(33);  // ~30 Hz, also while the page is hidden
    connect(timer_, &QTimer::timeout, this, &SessionPage::tick);
    connect(worker_, &SessionWorker::finished, this, &SessionPage::onFinished);
    connect(controls_, &SessionControls::choicesChanged, this, &SessionPage::refreshOffer);
    connect(controls_, &SessionControls::weightsChanged, this, &SessionPage::showWarmOffer);
    connect(controls_, &SessionControls::startRequested, this, &SessionPage::start);
    connect(controls_, &SessionControls::pauseToggled, this, &SessionPage::togglePause);
    connect(controls_, &SessionControls::stopRequested, this, [this] {
        if (sessionRunning()) worker_->control().stop();
    });
    connect(summary_, &SessionSummaryCard::saveNoteRequested, this, &SessionPage::saveNote);
    connect(summary_, &SessionSummaryCard::newSessionRequested, this, &SessionPage::backToControls);
    refresh();
    // Another station's (or another page's) new subject or exercise is in the pickers at once;
    // never while a session runs (its choices stay as started) or while the server is away.
    const auto refreshShown = [this] {
        if (isVisible() && !sessionRunning() && !context_.database.connection().isLost()) refresh();
    };
    connect(&context_.worker, &DatabaseWorker::subjectsChanged, this, refreshShown);
    connect(&context_.worker, &DatabaseWorker::exercisesChanged, this, refreshShown);
}

SessionPage::~SessionPage() = default;

bool SessionPage::sessionRunning() const { return worker_->running(); }

void SessionPage::stopThen(std::function<void()> stopped) {
    if (!sessionRunning()) {
        stopped();
        return;
    }
    when_stopped_ = std::move(stopped);
    worker_->control().stop(db::StopCause::Quit);  // the application's stop: ended early
}

void SessionPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (!sessionRunning()) refresh();
}

void SessionPage::refresh() {
    // Read first: a clinic server that is away fails the read, and the pickers then keep what
    // they list (a page shown must never throw out of its event).
    std::vector<db::Subject> subjects;
    std::vector<db::ExerciseRecord> exercises;
    try {
        DatabaseReads reads(context_.database.connection());
        subjects = reads.subjects(false);
        exercises = reads.exercises();
    } catch (const std::exception& e) {
        controls_->setStartReason(
            context_.database.connection().isLost()
                ? tr("The clinic server is unreachable: the subjects and exercises are read "
                     "again when it is back.")
                : tr("The subjects and exercises cannot be read now: %1")
                      .arg(QString::fromUtf8(e.what())));
        return;
    }
    refreshing_ = true;
    QComboBox* subject = controls_->subjectPicker();
    // The first time, the choices of the last session started here (QSettings).
    const QSettings settings;
    const bool first = subject->count() == 0;
    const QString keep_subject = first
                                     ? settings.value(QStringLiteral("session/subject")).toString()
                                     : subject->currentText();
    subject->clear();
    for (const db::Subject& s : subjects) subject->addItem(QString::fromStdString(s.code));
    if (const int i = subject->findText(keep_subject); i >= 0) subject->setCurrentIndex(i);
    QComboBox* exercise = controls_->exercisePicker();
    const QString keep_exercise =
        first ? settings.value(QStringLiteral("session/exercise")).toString()
              : exercise->currentText();
    exercise->clear();
    for (const db::ExerciseRecord& e : exercises)
        exercise->addItem(QString::fromStdString(e.exercise.name));
    AssessmentChoice::addTo(exercise);
    if (const int i = exercise->findText(keep_exercise); i >= 0) exercise->setCurrentIndex(i);
    if (first) {
        for (const char* key : {"session/controller", "session/backend"}) {
            QComboBox* box = QString::fromLatin1(key).endsWith(QStringLiteral("controller"))
                                 ? controls_->controllerPicker()
                                 : controls_->backendPicker();
            const int i = box->findData(settings.value(QString::fromLatin1(key)));
            if (i >= 0 && box->model()->flags(box->model()->index(i, 0)) & Qt::ItemIsEnabled)
                box->setCurrentIndex(i);
        }
    }
    refreshing_ = false;
    refreshOffer();
}

void SessionPage::setInjections(std::vector<std::string> injections) {
    freezes_ = WindowFreeze::take(injections);  // the GUI's own; the rest go to the loop
    worker_->setInjections(std::move(injections));
}

std::optional<services::StoredRun> SessionPage::resolveChoices(QString* error) const {
    const QString subject = controls_->subjectPicker()->currentText();
    if (subject.isEmpty()) {
        *error = tr("Add a subject on the Subjects page first.");
        return std::nullopt;
    }
    if (controls_->exercisePicker()->currentText().isEmpty()) {
        *error = tr("Add an exercise on the Exercises page first.");
        return std::nullopt;
    }
    services::RunRequest base;
    base.config_path = config_path_.toStdString();
    try {
        // The assessment runs with its own fixed-gain controller, not the chosen one.
        if (AssessmentChoice::isChosen(controls_->exercisePicker()))
            return services::resolveStoredAssessment(context_.database, subject.toStdString(),
                                                     base);
        base.controller = controls_->controllerKind().toStdString();
        return services::resolveStoredRun(context_.database, subject.toStdString(),
                                          controls_->exercisePicker()->currentText().toStdString(),
                                          base);
    } catch (const std::exception& e) {
        *error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

void SessionPage::refreshOffer() {
    if (refreshing_ || sessionRunning()) return;
    // The assessment's own face: its fixed-gain controller, shown and locked.
    controls_->setAssessment(AssessmentChoice::isChosen(controls_->exercisePicker()));
    QString error;
    const auto stored = resolveChoices(&error);
    controls_->setStartReason(error);
    // The bar keeps the last session's end while its summary is shown.
    const bool idle = left_->currentWidget() == controls_;
    if (!stored) {
        if (idle) bar_->clearPlan();
        controls_->setWeightsChoices({});
        return;
    }
    if (idle) bar_->setPlan(approachSeconds(stored->run), stored->run.duration);
    if (stored->run.isAssessment()) {  // its own controller: no learned weights offered
        controls_->setWeightsChoices({});
        return;
    }
    const auto controller = makeController(stored->run.config, stored->run.plant);
    services::WeightsOffer offer;
    try {
        offer = services::offerWeights(context_.database, stored->subject, *controller);
    } catch (const std::exception& e) {  // the server went away since the choices were read
        controls_->setStartReason(QString::fromUtf8(e.what()));
        controls_->setWeightsChoices({});
        return;
    }
    // The offer is a completed session's set; those of newer unfinished sessions follow,
    // marked, to be picked on purpose.
    QList<WeightsItem> items;
    const auto item = [](const db::WeightsRecord& w) {
        return WeightsItem{
            w.version, *w.session_id, w.fromFinishedSession(),
            w.session_status ? SessionText::status(*w.session_status) : tr("unknown"),
            SessionText::localTimeInWords(w.created_at)};
    };
    if (offer.match && offer.match->session_id) items << item(*offer.match);
    for (const db::WeightsRecord& w : offer.unfinished) {
        if (w.session_id) items << item(w);
    }
    controls_->setWeightsChoices(items);
}

void SessionPage::showWarmOffer() {
    // Idle, the bar says what Start would use; a session's own start and end say theirs.
    if (!sessionRunning() && left_->currentWidget() == controls_)
        bar_->setWarmStart(controls_->weightsChosenText());
}

void SessionPage::start() {
    if (sessionRunning()) return;
    QString error;
    auto stored = resolveChoices(&error);
    if (!stored) {
        controls_->setStartReason(error);
        return;
    }
    if (start_blocker_) {  // the station check on the Device page
        if (const QString busy = start_blocker_(); !busy.isEmpty()) {
            controls_->setStartReason(busy);
            return;
        }
    }
    // The emulated bench stays powered while the application runs: homed once, there.
    std::shared_ptr<hal::HardwareBackend> bench;
    if (controls_->backendKey() == QStringLiteral("can-emulated")) {
        if (!context_.bench->homed()) {
            controls_->setStartReason(
                tr("The emulated CAN bench has not been homed since ExoRehab started: home it "
                   "on the Device page, with no patient attached, then start the session."));
            return;
        }
        bench = context_.bench->backend();
    }
    for (WindowFreeze& f : freezes_) f.rearm();
    QSettings settings;
    settings.setValue(QStringLiteral("session/subject"), controls_->subjectPicker()->currentText());
    settings.setValue(QStringLiteral("session/exercise"),
                      controls_->exercisePicker()->currentText());
    settings.setValue(QStringLiteral("session/controller"),
                      controls_->controllerPicker()->currentData());
    settings.setValue(QStringLiteral("session/backend"), controls_->backendPicker()->currentData());
    const db::WeightsChoice weights = controls_->weightsChoice();
    clock_.reset(stored->run.duration);
    paused_ = false;
    abort_reason_.clear();
    backend_ = controls_->backendKey();
    assessment_ = stored->run.isAssessment();
    plots_->begin(stored->run.config.nn_itsm.delta);
    event_lines_->clear();
    // The session and its audit rows name who started it.
    if (!worker_->start(context_.database.path(), std::move(*stored), weights,
                        backend_.toStdString(), accounts::auditUser(context_.user.actor()),
                        std::move(bench)))
        return;
    controls_->setRunning(true, false);
    bar_->setState(SessionState::Preparing);
    bar_->setSessionId(0);
    bar_->setWarmStart(controls_->weightsChosenText());
    bar_->setTimes(0.0, clock_.total(), 0.0);
    bar_->setDrives(backend_ == QStringLiteral("sim") ? tr("drives: simulator")
                                                      : tr("drives: enabling"));
    timer_->start();
}

void SessionPage::togglePause() {
    if (!sessionRunning()) return;
    paused_ = !paused_;
    if (paused_)
        worker_->control().pause();
    else
        worker_->control().resume();
    controls_->setRunning(true, paused_);
}

void SessionPage::emergencyStop() {
    // Straight into the loop's lock-free mailbox: acts on the next control cycle.
    if (sessionRunning()) worker_->control().emergencyStop();
}

void SessionPage::tick() {
    if (!worker_->hasFeed()) return;
    const TelemetrySample* last = nullptr;
    TelemetrySample newest;
    worker_->feed().drain([this](const TimedEvent& e) { onEvent(e); },
                          [&](const TelemetrySample& s) {
                              plots_->append(s);
                              clock_.add(s);
                              newest = s;
                              last = &newest;
                          });
    if (last != nullptr) {
        updateReadout(readout_, *last);
        // Each drive's own state, from its statusword (a fault event names it as well).
        if (backend_ != QStringLiteral("sim"))
            bar_->setDrives(DriveStateText::drives(last->statusword));
    }
    event_lines_->setDisplayDrops(worker_->feed().droppedSamples(), clock_.exercise());
    if (clock_.lastT()) {
        for (WindowFreeze& f : freezes_)
            f.maybeFreeze(clock_.exercise());  // --inject window-freeze
    }
    const SessionState state = worker_->control().state();
    if (const auto id = worker_->feed().sessionId(); id > 0) bar_->setSessionId(id);
    // An assessment's plan shrinks as its stretches meet the patient's end-feel.
    if (const double planned = worker_->control().plannedDuration(); planned > 0.0)
        clock_.setTotal(planned);
    bar_->setState(state, abort_reason_);
    bar_->setTimes(clock_.exercise(), clock_.total(), clock_.rest(), clock_.approach(),
                   clock_.pause());
    plots_->repaintPlots();
}

void SessionPage::onEvent(const TimedEvent& timed) {
    const SessionEvent& e = timed.event;
    // A stall warning is news, not the reason the session ended.
    if (EventText::isTrip(static_cast<int>(e.code))) {
        db::StoredEvent words;
        words.code = static_cast<int>(e.code);
        if (e.joint >= 0) words.joint = e.joint;
        words.value1 = e.values[0];
        words.value2 = e.values[1];
        const QString text = EventText::event(words);
        if (abort_reason_.isEmpty()) abort_reason_ = text;
        if (e.code == EventCode::HardwareFault) bar_->setDrives(text);
    }
    event_lines_->add(timed);
}

void SessionPage::onFinished() {
    tick();  // what is left in the feed
    timer_->stop();
    plots_->repaintPlots();
    const SessionOutcome& o = worker_->outcome();
    controls_->setRunning(false, false);
    if (!o.started) {
        bar_->setState(SessionState::Aborted, tr("could not start"));
        summary_->showError(o.error);
    } else {
        showEnd();
    }
    left_->setCurrentWidget(summary_);
    emit sessionEnded();
    if (when_stopped_) std::exchange(when_stopped_, nullptr)();
}

void SessionPage::showEnd() {
    const services::RecordedReport& r = *worker_->outcome().report;
    bar_->setEnded(r.recorded.status,
                   EventText::endReason(r.recorded.end_cause, r.recorded.end_reason));
    // The exercise given against the plan, as the records keep them.
    const db::ExerciseTime& x = r.session.exercise;
    bar_->setEndTimes(SessionText::exerciseTime(x), clock_.rest());
    bar_->setSessionId(r.recorded.session_id);
    const auto& w = r.recorded.initial_weights;
    // Named as the weights' box named it: the set's version and the session that learned it.
    bar_->setWarmStart(
        !w || !w->session_id ? QString()
        : w->fromFinishedSession()
            ? tr("v%1 of session #%2").arg(w->version).arg(*w->session_id)
            : tr("v%1 of session #%2 (did not complete)").arg(w->version).arg(*w->session_id));
    summary_->show(r);
    if (assessment_)
        impedance_card_->showResult(r.recorded.session_id, r.impedance,
                                    ImpedanceText::notEstimated(r.impedance_not_estimated));
}

void SessionPage::saveNote(std::int64_t id, const QString& text) {
    summary_->setSaveResult(tr("Saving the note…"));
    context_.worker.request<Done>(
        this,
        [id, note = text.toStdString(), actor = context_.user.actor()](db::Connection& c) {
            records::setSessionNote(c, actor, id, note);
            return Done{};
        },
        [this, id](DbResult<Done> r) {
            if (!r.ok()) {
                summary_->setSaveResult(tr("The note was not saved: %1").arg(r.error));
                return;
            }
            summary_->setSaveResult(tr("Note saved with session #%1.").arg(id));
            context_.worker.announce(DatabaseWorker::Change::Sessions, 0);
        });
}

void SessionPage::backToControls() {
    // Nothing of the last session stays: it is in its summary on the History page.
    left_->setCurrentWidget(controls_);
    bar_->reset();
    clearReadout(readout_);
    plots_->clear();
    event_lines_->clear();
    summary_->clear();
    impedance_card_->clear();
    clock_.reset(0.0);
    abort_reason_.clear();
    refresh();  // and the bar's plan for the chosen exercise
}

}  // namespace exo::ui
