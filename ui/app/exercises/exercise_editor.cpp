#include "ui/app/exercises/exercise_editor.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QVBoxLayout>

#include "ui/app/common/form_widgets.h"
#include "ui/app/common/units.h"
#include "ui/app/exercises/exercise_check.h"
#include "ui/app/exercises/joint_sinusoid_editor.h"
#include "ui/app/exercises/preset_text.h"

namespace exo::ui {
namespace {

QDoubleSpinBox* secondsSpin(const QString& name, const QString& accessible, double lo, double hi,
                            QWidget* parent) {
    auto* s = new QDoubleSpinBox(parent);
    s->setObjectName(name);
    s->setAccessibleName(accessible);
    s->setRange(lo, hi);
    s->setDecimals(1);
    s->setSuffix(QCoreApplication::translate("exo::ui::ExerciseEditor", " s"));
    s->setMinimumWidth(120);
    return s;
}

}  // namespace

ExerciseEditor::ExerciseEditor(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("exerciseEditor"));
    // A preset's values are disabled but must stay readable: dark grey, not the faint default.
    QPalette readable = palette();
    readable.setColor(QPalette::Disabled, QPalette::Text, QColor(0x40, 0x40, 0x40));
    readable.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x40, 0x40, 0x40));
    setPalette(readable);
    name_ = makeLineEdit(QStringLiteral("exerciseNameEdit"), tr("Exercise name"),
                         tr("e.g. slow elbow flexion"), this);
    name_error_ = makeErrorLabel(QStringLiteral("exerciseNameError"), this);
    duration_ =
        secondsSpin(QStringLiteral("durationSpin"), tr("Duration in seconds"), 0.0, 3600.0, this);
    ramp_in_ =
        secondsSpin(QStringLiteral("rampInSpin"), tr("Ramp-in in seconds"), 0.0, 3600.0, this);
    ramp_in_->setToolTip(tr("Seconds over which the motion grows from rest to its full amplitude"));
    ramp_in_error_ = makeErrorLabel(QStringLiteral("rampInError"), this);
    notes_ = makeLineEdit(QStringLiteral("exerciseNotesEdit"), tr("Exercise notes"), {}, this);
    start_ = new QLabel(this);
    start_->setObjectName(QStringLiteral("startPositionLabel"));
    start_->setWordWrap(true);

    auto* general = new QFormLayout;
    general->addRow(tr("Name"), fieldWithUnit(name_, {}, name_error_, this));
    general->addRow(tr("Duration"), duration_);
    general->addRow(tr("Ramp-in"), fieldWithUnit(ramp_in_, {}, ramp_in_error_, this));
    general->addRow(tr("Notes"), notes_);
    auto* joints = new QHBoxLayout;
    const QString keys[kJoints] = {QStringLiteral("shoulder"), QStringLiteral("elbow")};
    for (int j = 0; j < kJoints; ++j) {
        auto* editor = new JointSinusoidEditor(keys[j], ExerciseCheck::jointName(j), this);
        joints_[static_cast<size_t>(j)] = editor;
        joints->addWidget(editor);
        connect(editor, &JointSinusoidEditor::changed, this, &ExerciseEditor::changed);
    }
    auto* formula = new QLabel(tr("Each joint follows q(t) = A + B sin(ω t + φ)."), this);
    formula->setObjectName(QStringLiteral("formulaLabel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(general);
    layout->addWidget(formula);
    layout->addLayout(joints);
    layout->addWidget(start_);

    connect(name_, &QLineEdit::textChanged, this, &ExerciseEditor::changed);
    connect(notes_, &QLineEdit::textChanged, this, &ExerciseEditor::changed);
    connect(duration_, &QDoubleSpinBox::valueChanged, this, &ExerciseEditor::changed);
    connect(ramp_in_, &QDoubleSpinBox::valueChanged, this, &ExerciseEditor::changed);
    connect(this, &ExerciseEditor::changed, this, &ExerciseEditor::updateStartText);
}

void ExerciseEditor::setRecord(const db::ExerciseRecord& record, bool editable) {
    shown_ = record;
    editable_ = editable;
    {
        const QSignalBlocker b1(name_), b2(duration_), b3(ramp_in_), b4(notes_);
        name_->setText(QString::fromStdString(record.exercise.name));
        duration_->setValue(record.exercise.duration);
        ramp_in_->setValue(record.ramp_in_s);
        notes_->setText(PresetText::note(record));
        notes_->setToolTip(PresetText::source(record));  // the paper, for those who ask
        for (int j = 0; j < kJoints; ++j) {
            joints_[static_cast<size_t>(j)]->setSinusoid(
                record.exercise.joints[static_cast<size_t>(j)]);
        }
    }
    for (QWidget* w : std::initializer_list<QWidget*>{name_, duration_, ramp_in_, notes_}) {
        w->setEnabled(editable);
    }
    for (auto* j : joints_) j->setEditable(editable);
    setNameError({});
    setRampInError({});
    updateStartText();
}

db::ExerciseRecord ExerciseEditor::record() const {
    if (!editable_) return shown_;
    db::ExerciseRecord r = shown_;
    r.id = 0;
    r.is_preset = false;
    r.exercise.name = name_->text().trimmed().toStdString();
    r.exercise.duration = duration_->value();
    r.ramp_in_s = ramp_in_->value();
    r.notes = notes_->text().toStdString();
    for (int j = 0; j < kJoints; ++j) {
        r.exercise.joints[static_cast<size_t>(j)] = joints_[static_cast<size_t>(j)]->sinusoid();
    }
    return r;
}

void ExerciseEditor::setNameError(const QString& message) { setFieldError(name_error_, message); }

void ExerciseEditor::setRampInError(const QString& message) {
    setFieldError(ramp_in_error_, message);
}

void ExerciseEditor::updateStartText() {
    const Exercise e = db::runnableExercise(record());  // with the ramp-in: starts at A
    const Vec2 q0 = startPosition(e);
    const QString where =
        tr("shoulder %1, elbow %2").arg(formatDegrees(q0[0]), formatDegrees(q0[1]));
    start_->setText(e.start_position
                        ? tr("Starts at rest at %1, then moves onto the motion.").arg(where)
                        : tr("Starts where the motion begins: %1.").arg(where));
}

}  // namespace exo::ui
