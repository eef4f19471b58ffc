#include "ui/app/session/session_controls.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include "ui/report/controller_text.h"

namespace exo::ui {
namespace {

QComboBox* picker(const QString& name, const QString& accessible, QWidget* parent) {
    auto* c = new QComboBox(parent);
    c->setObjectName(name);
    c->setAccessibleName(accessible);
    c->setMinimumContentsLength(14);
    return c;
}

QPushButton* bigButton(const QString& name, const QString& text, QWidget* parent) {
    auto* b = new QPushButton(text, parent);
    b->setObjectName(name);
    b->setAccessibleName(text);
    b->setMinimumHeight(48);
    QFont f = b->font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    f.setBold(true);
    b->setFont(f);
    return b;
}

QLabel* note(const QString& name, QWidget* parent) {
    auto* l = new QLabel(parent);
    l->setObjectName(name);
    l->setAccessibleName(name);
    l->setWordWrap(true);
    l->setTextFormat(Qt::PlainText);
    return l;
}

}  // namespace

SessionControls::SessionControls(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("sessionControls"));
    setAccessibleName(tr("Session choices and controls"));
    subject_ = picker(QStringLiteral("sessionSubjectPicker"), tr("Subject"), this);
    exercise_ = picker(QStringLiteral("sessionExercisePicker"), tr("Exercise"), this);
    controller_ = picker(QStringLiteral("sessionControllerPicker"), tr("Controller"), this);
    // Named by what they do; each one's line under the picker and in its item's tooltip.
    for (const char* kind : {"nn-itsm", "berghuis", "slotine-li", "pd"}) {
        controller_->addItem(ControllerText::name(kind), QString::fromLatin1(kind));
        controller_->setItemData(controller_->count() - 1, ControllerText::explanation(kind),
                                 Qt::ToolTipRole);
    }
    controller_info_ = note(QStringLiteral("sessionControllerInfo"), this);
    controller_info_->setStyleSheet(QStringLiteral("color: #555;"));
    backend_ = picker(QStringLiteral("sessionBackendPicker"), tr("Backend"), this);
    addBackends();

    weights_ = new QCheckBox(tr("Start from this subject's learned weights"), this);
    weights_->setObjectName(QStringLiteral("sessionWeightsCheck"));
    weights_->setAccessibleName(tr("Start from this subject's learned weights"));
    weights_pick_ =
        picker(QStringLiteral("sessionWeightsPicker"), tr("Which learned weights"), this);
    weights_why_ = note(QStringLiteral("sessionWeightsInfo"), this);
    lock_reason_ = note(QStringLiteral("sessionLockReason"), this);
    start_reason_ = note(QStringLiteral("sessionStartReason"), this);

    start_ = bigButton(QStringLiteral("sessionStartButton"), tr("Start"), this);
    pause_ = bigButton(QStringLiteral("sessionPauseButton"), tr("Pause"), this);
    stop_ = bigButton(QStringLiteral("sessionStopButton"), tr("Stop (return to rest)"), this);
    stop_->setMinimumHeight(60);

    auto* form = new QFormLayout;
    form->addRow(tr("Subject"), subject_);
    form->addRow(tr("Exercise"), exercise_);
    form->addRow(tr("Controller"), controller_);
    form->addRow(tr("Backend"), backend_);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->addLayout(form);
    column->addWidget(controller_info_);
    column->addWidget(weights_);
    column->addWidget(weights_pick_);
    column->addWidget(weights_why_);
    column->addWidget(lock_reason_);
    column->addStretch(1);
    column->addWidget(start_reason_);
    column->addWidget(start_);
    column->addWidget(pause_);
    column->addWidget(stop_);

    for (QComboBox* c : {subject_, exercise_, controller_, backend_}) {
        connect(c, &QComboBox::currentIndexChanged, this, &SessionControls::choicesChanged);
    }
    connect(controller_, &QComboBox::currentIndexChanged, this,
            &SessionControls::explainController);
    explainController();
    connect(weights_, &QCheckBox::toggled, this, &SessionControls::showWeightsPick);
    connect(weights_pick_, &QComboBox::currentIndexChanged, this,
            &SessionControls::showWeightsPick);
    connect(start_, &QPushButton::clicked, this, &SessionControls::startRequested);
    connect(pause_, &QPushButton::clicked, this, &SessionControls::pauseToggled);
    connect(stop_, &QPushButton::clicked, this, &SessionControls::stopRequested);
    setRunning(false, false);
}

void SessionControls::addBackends() {
    backend_->addItem(tr("Simulator"), QStringLiteral("sim"));
    backend_->addItem(tr("Emulated CAN"), QStringLiteral("can-emulated"));
    backend_->addItem(tr("SocketCAN can0"), QStringLiteral("can:can0"));
    if (!QFileInfo::exists(QStringLiteral("/sys/class/net/can0"))) {
        auto* model = qobject_cast<QStandardItemModel*>(backend_->model());
        QStandardItem* item = model->item(2);
        item->setEnabled(false);
        item->setText(tr("SocketCAN can0 (this computer has no SocketCAN interface can0)"));
        item->setToolTip(tr("this computer has no SocketCAN interface can0"));
    }
}

QString SessionControls::controllerKind() const { return controller_->currentData().toString(); }

void SessionControls::explainController() {
    controller_info_->setText(ControllerText::explanation(controllerKind().toStdString()));
}

QString SessionControls::backendKey() const { return backend_->currentData().toString(); }

void SessionControls::setWeightsChoices(const QList<WeightsItem>& items) {
    weights_items_ = items;
    const QSignalBlocker block(weights_pick_);
    weights_pick_->clear();
    for (const WeightsItem& item : items) {
        // Named by how that session ended: completed, or stopped by the therapist.
        weights_pick_->addItem(item.completed ? tr("v%1 of session #%2 (%3)")
                                                    .arg(item.version)
                                                    .arg(item.session_id)
                                                    .arg(item.status)
                                              : tr("v%1 of session #%2 (%3, did not complete)")
                                                    .arg(item.version)
                                                    .arg(item.session_id)
                                                    .arg(item.status));
    }
    const bool offer = !items.isEmpty() && items.front().completed;
    weights_->setChecked(offer);  // an unfinished session's set only on purpose
    weights_->setEnabled(!items.isEmpty() && !running_);
    showWeightsPick();
}

void SessionControls::showWeightsPick() {
    const int i = weights_pick_->currentIndex();
    const bool has = i >= 0 && i < weights_items_.size();
    // The list only when there is something to pick besides the offer.
    const bool others = weights_items_.size() > (has && weights_items_.front().completed ? 1 : 0);
    weights_pick_->setVisible(others);
    weights_pick_->setEnabled(others && weights_->isChecked() && !running_);
    weights_->setText(has && weights_items_.front().completed && !others
                          ? tr("Start from learned weights v%1 of session #%2")
                                .arg(weights_items_.front().version)
                                .arg(weights_items_.front().session_id)
                          : tr("Start from this subject's learned weights"));
    if (assessment_) {
        weights_why_->setText(
            tr("The assessment runs its own fixed-gain controller: it starts "
               "from no learned weights and saves none."));
    } else if (!has) {
        weights_why_->setText(tr("no learned weights for this controller yet"));
    } else if (!weights_->isChecked()) {
        weights_why_->setText(tr("Starts from scratch."));
    } else if (weights_items_[i].completed) {
        weights_why_->setText(tr("Learned in session #%1 on %2.")
                                  .arg(weights_items_[i].session_id)
                                  .arg(weights_items_[i].saved));
    } else {
        weights_why_->setText(
            tr("Session #%1 did not complete: its weights may have adapted to a fault. "
               "Use them only on purpose.")
                .arg(weights_items_[i].session_id));
    }
    emit weightsChanged();
}

QString SessionControls::weightsChosenText() const {
    const int i = weights_pick_->currentIndex();
    if (assessment_ || !weights_->isChecked() || i < 0 || i >= weights_items_.size()) return {};
    const WeightsItem& item = weights_items_[i];
    return item.completed
               ? tr("v%1 of session #%2").arg(item.version).arg(item.session_id)
               : tr("v%1 of session #%2 (did not complete)").arg(item.version).arg(item.session_id);
}

db::WeightsChoice SessionControls::weightsChoice() const {
    const int i = weights_pick_->currentIndex();
    if (!weights_->isChecked() || i < 0 || i >= weights_items_.size())
        return db::WeightsChoice::scratch();
    const WeightsItem& item = weights_items_[i];
    return item.completed ? db::WeightsChoice::latestCompleted()
                          : db::WeightsChoice::fromSession(item.session_id);
}

void SessionControls::setAssessment(bool chosen) {
    if (chosen == assessment_) return;
    assessment_ = chosen;
    const QSignalBlocker block(controller_);
    if (chosen) {
        chosen_controller_ = controller_->currentIndex();
        controller_->addItem(ControllerText::name("assessment-pd"),
                             QStringLiteral("assessment-pd"));
        controller_->setCurrentIndex(controller_->count() - 1);
    } else {
        controller_->removeItem(controller_->count() - 1);
        controller_->setCurrentIndex(chosen_controller_);
    }
    explainController();  // the picker's signals were blocked
    setRunning(running_, false);
    weights_->setVisible(!chosen);
    showWeightsPick();
}

void SessionControls::setRunning(bool running, bool paused) {
    running_ = running;
    for (QComboBox* c : {subject_, exercise_, controller_, backend_}) {
        c->setEnabled(!running);
        c->setToolTip(running ? tr("locked while a session runs") : QString());
    }
    if (assessment_ && !running) {  // the assessment's own: nothing to choose
        controller_->setEnabled(false);
        controller_->setToolTip(tr("the assessment runs its own fixed-gain controller"));
    }
    weights_->setEnabled(!running && !weights_items_.isEmpty());
    weights_pick_->setEnabled(!running && weights_->isChecked() && weights_pick_->count() > 0);
    lock_reason_->setText(running ? tr("The choices are locked while a session runs.") : QString());
    // For choosing: while a session runs its room goes to the Stop button.
    controller_info_->setVisible(!running);
    start_->setEnabled(!running && start_reason_->text().isEmpty());
    pause_->setEnabled(running);
    pause_->setText(paused ? tr("Resume") : tr("Pause"));
    pause_->setAccessibleName(pause_->text());
    stop_->setEnabled(running);
}

void SessionControls::setStartReason(const QString& why_not) {
    start_reason_->setText(why_not);
    start_->setEnabled(!running_ && why_not.isEmpty());
}

}  // namespace exo::ui
