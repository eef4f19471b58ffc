#include "ui/app/exercises/joint_sinusoid_editor.h"

#include <numbers>

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>

#include "ui/app/common/units.h"

namespace exo::ui {

JointSinusoidEditor::JointSinusoidEditor(const QString& key, const QString& title, QWidget* parent)
    : QGroupBox(title, parent) {
    setObjectName(key + QStringLiteral("Editor"));
    setAccessibleName(title);
    setLayout(new QFormLayout);
    // Ranges wider than any device: the check explains what is too far, the box does not
    // silently clip it.
    a_ = addField(key + QStringLiteral("ASpin"), tr("Centre A"),
                  tr("%1 centre A in degrees").arg(title), tr(" °"), -360.0, 360.0, 1,
                  tr("The angle the motion swings around"));
    b_ = addField(key + QStringLiteral("BSpin"), tr("Amplitude B"),
                  tr("%1 amplitude B in degrees").arg(title), tr(" °"), -360.0, 360.0, 1,
                  tr("How far the motion goes each side of the centre"));
    omega_ = addField(key + QStringLiteral("OmegaSpin"), tr("Frequency ω"),
                      tr("%1 frequency omega in radians per second").arg(title), tr(" rad/s"), 0.0,
                      20.0, 3, tr("2π rad/s is one cycle a second"));
    // The speed as a therapist counts it, beside the paper's rad/s.
    period_ = new QLabel(this);
    period_->setObjectName(key + QStringLiteral("PeriodLabel"));
    period_->setStyleSheet(QStringLiteral("color: #555;"));
    static_cast<QFormLayout*>(layout())->addRow(QString(), period_);
    connect(omega_, &QDoubleSpinBox::valueChanged, this, &JointSinusoidEditor::showPeriod);
    showPeriod();
    phi_ = addField(key + QStringLiteral("PhiSpin"), tr("Phase φ"),
                    tr("%1 phase phi in degrees").arg(title), tr(" °"), -360.0, 360.0, 1,
                    tr("Where in its cycle the motion starts"));
}

QDoubleSpinBox* JointSinusoidEditor::addField(const QString& object_name, const QString& label,
                                              const QString& accessible, const QString& suffix,
                                              double lo, double hi, int decimals,
                                              const QString& help) {
    auto* spin = new QDoubleSpinBox(this);
    spin->setObjectName(object_name);
    spin->setAccessibleName(accessible);
    spin->setToolTip(help);
    spin->setRange(lo, hi);
    spin->setDecimals(decimals);
    spin->setSuffix(suffix);
    spin->setKeyboardTracking(true);
    spin->setMinimumWidth(120);
    connect(spin, &QDoubleSpinBox::valueChanged, this, &JointSinusoidEditor::changed);
    static_cast<QFormLayout*>(layout())->addRow(label, spin);
    return spin;
}

void JointSinusoidEditor::setSinusoid(const JointSinusoid& s) {
    const QSignalBlocker ba(a_), bb(b_), bo(omega_), bp(phi_);
    a_->setValue(toDegrees(s.A));
    b_->setValue(toDegrees(s.B));
    omega_->setValue(s.omega);
    phi_->setValue(toDegrees(s.phi));
    showPeriod();
}

QString JointSinusoidEditor::periodText() const { return period_->text(); }

void JointSinusoidEditor::showPeriod() {
    const double omega = omega_->value();
    if (omega <= 0.0) {
        period_->setText(tr("no motion (ω is 0)"));
        return;
    }
    const double period = 2.0 * std::numbers::pi / omega;
    const QLocale locale;
    period_->setText(
        tr("one cycle every %1 s (%2 a minute)")
            .arg(locale.toString(period, 'f', 1), locale.toString(60.0 / period, 'f', 1)));
}

JointSinusoid JointSinusoidEditor::sinusoid() const {
    return {toRadians(a_->value()), toRadians(b_->value()), omega_->value(),
            toRadians(phi_->value())};
}

void JointSinusoidEditor::setEditable(bool editable) {
    for (auto* spin : {a_, b_, omega_, phi_}) spin->setEnabled(editable);
}

}  // namespace exo::ui
