#include "ui/app/subjects/subject_form_dialog.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/app/common/form_widgets.h"
#include "ui/app/common/units.h"

namespace exo::ui {
namespace {

QComboBox* makeCombo(const QString& name, const QString& accessible, QWidget* parent) {
    auto* c = new QComboBox(parent);
    c->setObjectName(name);
    c->setAccessibleName(accessible);
    return c;
}

}  // namespace

SubjectFormDialog::SubjectFormDialog(const std::array<JointLimits, kJoints>& device_limits,
                                     Store store, const std::optional<db::Subject>& existing,
                                     QWidget* parent)
    : QDialog(parent),
      check_(device_limits),
      store_(std::move(store)),
      editing_(existing.has_value()) {
    setObjectName(QStringLiteral("subjectFormDialog"));
    setWindowTitle(editing_ ? tr("Edit subject %1").arg(QString::fromStdString(existing->code))
                            : tr("New subject"));
    buildForm(existing);
    if (existing) fill(*existing);
}

void SubjectFormDialog::buildForm(const std::optional<db::Subject>& existing) {
    auto* form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::DontWrapRows);
    auto addRow = [&](SubjectField f, const QString& label, QWidget* field, const QString& unit,
                      const QString& error_name) {
        errors_[f] = makeErrorLabel(error_name, this);
        form->addRow(label, fieldWithUnit(field, unit, errors_[f], this));
    };

    code_ = makeLineEdit(QStringLiteral("codeEdit"), tr("Subject code"), tr("e.g. P-0042"), this);
    code_->setReadOnly(editing_);
    code_->setToolTip(tr("A pseudonymous code, never a name"));
    addRow(SubjectField::Code, tr("Code"), code_, {}, QStringLiteral("codeError"));

    sex_ = makeCombo(QStringLiteral("sexCombo"), tr("Sex"), this);
    // Nothing chosen for a new subject: a record says F or M because someone chose it.
    sex_->addItem(tr("choose…"), QString());
    sex_->addItem(tr("F"), QStringLiteral("F"));
    sex_->addItem(tr("M"), QStringLiteral("M"));
    addRow(SubjectField::Sex, tr("Sex"), sex_, {}, QStringLiteral("sexError"));

    birth_year_ =
        makeLineEdit(QStringLiteral("birthYearEdit"), tr("Birth year"), tr("e.g. 1961"), this);
    addRow(SubjectField::BirthYear, tr("Birth year"), birth_year_, {},
           QStringLiteral("birthYearError"));
    mass_ = makeLineEdit(QStringLiteral("massEdit"), tr("Body mass in kilograms"), tr("e.g. 72.5"),
                         this);
    addRow(SubjectField::Mass, tr("Body mass"), mass_, tr("kg"), QStringLiteral("massError"));
    height_ =
        makeLineEdit(QStringLiteral("heightEdit"), tr("Height in metres"), tr("e.g. 1.72"), this);
    addRow(SubjectField::Height, tr("Height"), height_, tr("m"), QStringLiteral("heightError"));

    side_ = makeCombo(QStringLiteral("dominantSideCombo"), tr("Dominant side"), this);
    side_->addItem(tr("not given"), QString());
    side_->addItem(tr("left"), QStringLiteral("left"));
    side_->addItem(tr("right"), QStringLiteral("right"));
    addRow(SubjectField::DominantSide, tr("Dominant side"), side_, {},
           QStringLiteral("dominantSideError"));

    form->addRow(tr("Shoulder range"), romRow(0));
    form->addRow(tr("Elbow range"), romRow(1));
    for (QLineEdit* edit : findChildren<QLineEdit*>())
        connect(edit, &QLineEdit::textChanged, this, &SubjectFormDialog::recheckShownErrors);
    for (QComboBox* combo : {sex_, side_})
        connect(combo, &QComboBox::currentIndexChanged, this,
                &SubjectFormDialog::recheckShownErrors);

    notes_ = new QPlainTextEdit(this);
    notes_->setObjectName(QStringLiteral("notesEdit"));
    notes_->setAccessibleName(tr("Notes"));
    notes_->setPlaceholderText(tr("Clinical notes (no names)"));
    notes_->setMaximumHeight(90);
    form->addRow(tr("Notes"), notes_);

    form_error_ = makeErrorLabel(QStringLiteral("formError"), this);
    save_button_ = new QPushButton(existing ? tr("Save changes") : tr("Add subject"), this);
    save_button_->setObjectName(QStringLiteral("saveSubjectButton"));
    save_button_->setAccessibleName(save_button_->text());
    save_button_->setDefault(true);
    auto* cancel = new QPushButton(tr("Cancel"), this);
    cancel->setObjectName(QStringLiteral("cancelSubjectButton"));
    cancel->setAccessibleName(tr("Cancel"));
    connect(save_button_, &QPushButton::clicked, this, [this] { save(); });
    connect(cancel, &QPushButton::clicked, this, &QDialog::reject);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(cancel);
    buttons->addWidget(save_button_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(form_error_);
    layout->addLayout(buttons);
    setMinimumWidth(520);
}

QWidget* SubjectFormDialog::romRow(int joint) {
    const QString joint_name = joint == 0 ? QStringLiteral("Shoulder") : QStringLiteral("Elbow");
    const QString label = joint == 0 ? tr("Shoulder") : tr("Elbow");
    RomEdits& r = rom_[static_cast<size_t>(joint)];
    r.min = makeLineEdit(QStringLiteral("rom%1MinEdit").arg(joint_name),
                         tr("%1 range minimum in degrees").arg(label), tr("min"), this);
    r.max = makeLineEdit(QStringLiteral("rom%1MaxEdit").arg(joint_name),
                         tr("%1 range maximum in degrees").arg(label), tr("max"), this);
    r.error = makeErrorLabel(QStringLiteral("rom%1Error").arg(joint_name), this);
    errors_[joint == 0 ? SubjectField::RomShoulder : SubjectField::RomElbow] = r.error;
    auto* pair = new QWidget(this);
    auto* row = new QHBoxLayout(pair);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(r.min);
    row->addWidget(new QLabel(tr("° to"), pair));
    row->addWidget(r.max);
    row->addWidget(new QLabel(tr("° (empty: the device's range)"), pair));
    return fieldWithUnit(pair, {}, r.error, this);
}

void SubjectFormDialog::fill(const db::Subject& s) {
    code_->setText(QString::fromStdString(s.code));
    sex_->setCurrentIndex(s.sex == 'M' ? 2 : 1);
    birth_year_->setText(QString::number(s.birth_year));
    mass_->setText(formatNumber(s.body_mass_kg, 1));
    height_->setText(formatNumber(s.height_m, 2));
    side_->setCurrentIndex(!s.dominant_side ? 0 : (*s.dominant_side == "left" ? 1 : 2));
    for (int j = 0; j < kJoints; ++j) {
        if (!s.rom[j]) continue;
        rom_[static_cast<size_t>(j)].min->setText(formatNumber(toDegrees(s.rom[j]->min), 0));
        rom_[static_cast<size_t>(j)].max->setText(formatNumber(toDegrees(s.rom[j]->max), 0));
    }
    notes_->setPlainText(QString::fromStdString(s.notes));
}

db::Subject SubjectFormDialog::draft(SubjectFieldErrors& typing) const {
    db::Subject s;
    s.code = code_->text().trimmed().toStdString();
    if (const QString sex = sex_->currentData().toString(); sex.isEmpty())
        typing[SubjectField::Sex] = tr("Choose F or M");
    else
        s.sex = sex.toStdString()[0];
    bool year_ok = false;
    s.birth_year = birth_year_->text().trimmed().toInt(&year_ok);
    if (!year_ok) typing[SubjectField::BirthYear] = tr("Enter the year of birth, e.g. 1961");
    if (auto m = parseNumber(mass_->text()))
        s.body_mass_kg = *m;
    else
        typing[SubjectField::Mass] = tr("Enter the body mass in kilograms, e.g. 72.5");
    if (auto h = parseNumber(height_->text()))
        s.height_m = *h;
    else
        typing[SubjectField::Height] = tr("Enter the height in metres, e.g. 1.72");
    const QString side = side_->currentData().toString();
    if (!side.isEmpty()) s.dominant_side = side.toStdString();
    for (int j = 0; j < kJoints; ++j) {
        const RomEdits& r = rom_[static_cast<size_t>(j)];
        const auto field = j == 0 ? SubjectField::RomShoulder : SubjectField::RomElbow;
        if (r.min->text().trimmed().isEmpty() && r.max->text().trimmed().isEmpty()) continue;
        const auto lo = parseNumber(r.min->text());
        const auto hi = parseNumber(r.max->text());
        if (!lo || !hi) {
            typing[field] = tr("Give both the minimum and the maximum in degrees, or neither");
            continue;
        }
        s.rom[j] = db::RangeOfMotion{toRadians(*lo), toRadians(*hi)};
    }
    s.notes = notes_->toPlainText().toStdString();
    return s;
}

SubjectFieldErrors SubjectFormDialog::currentErrors() const {
    SubjectFieldErrors typing;
    const db::Subject s = draft(typing);
    SubjectFieldErrors errors = check_.check(s);
    for (auto& [field, message] : typing) errors[field] = message;  // typing first
    return errors;
}

void SubjectFormDialog::recheckShownErrors() {
    // Only the messages on screen follow the typing: one goes (or changes) as the value
    // does; a field not yet complained about is not judged while it is being typed.
    const SubjectFieldErrors errors = currentErrors();
    for (auto& [field, label] : errors_) {
        if (label->isHidden()) continue;
        const auto it = errors.find(field);
        setFieldError(label, it == errors.end() ? QString() : it->second);
    }
}

void SubjectFormDialog::showErrors(const SubjectFieldErrors& errors) {
    for (auto& [field, label] : errors_) {
        const auto it = errors.find(field);
        setFieldError(label, it == errors.end() ? QString() : it->second);
    }
}

bool SubjectFormDialog::save() {
    if (saving_) return false;
    SubjectFieldErrors typing;
    const db::Subject s = draft(typing);
    const SubjectFieldErrors errors = currentErrors();
    showErrors(errors);
    setFieldError(form_error_, {});
    if (!errors.empty()) return false;
    saving_ = true;
    // Pending: the button says so, and the window stays responsive meanwhile.
    save_button_->setEnabled(false);
    save_button_->setText(tr("Saving…"));
    QPointer<SubjectFormDialog> self(this);
    store_(s, [self, s](DbResult<Done> r) {
        if (self) self->onStored(s, r);
    });
    return true;
}

void SubjectFormDialog::onStored(const db::Subject& s, const DbResult<Done>& r) {
    saving_ = false;
    save_button_->setEnabled(true);
    save_button_->setText(editing_ ? tr("Save changes") : tr("Add subject"));
    setFieldError(form_error_, {});
    if (r.ok()) {
        emit saved(QString::fromStdString(s.code));
        accept();
        return;
    }
    // The rules only the database can check (a code already in use), on their field.
    const SubjectFieldErrors placed = check_.place(r.issues);
    showErrors(placed);
    const QString message =
        r.busy ? tr("Not saved: the database stayed busy (a session is being recorded?). Try "
                    "again.")
        : placed.empty() ? tr("Not saved: %1").arg(r.error)
                         : tr("Not saved: see the field in red.");
    setFieldError(form_error_, message);
    emit saveFailed(message);
}

}  // namespace exo::ui
