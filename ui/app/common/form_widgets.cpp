#include "ui/app/common/form_widgets.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

namespace exo::ui {

QLabel* makeErrorLabel(const QString& object_name, QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setObjectName(object_name);
    label->setWordWrap(true);
    // Dark red: readable on the light window background (contrast over 4.5:1).
    label->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    // Its line is kept while it is hidden: a message coming or going moves no field.
    label->setMinimumHeight(label->fontMetrics().height());
    QSizePolicy policy = label->sizePolicy();
    policy.setRetainSizeWhenHidden(true);
    label->setSizePolicy(policy);
    label->setVisible(false);
    return label;
}

void setFieldError(QLabel* label, const QString& message) {
    label->setText(message);
    label->setAccessibleName(message);
    label->setVisible(!message.isEmpty());
}

QPushButton* makeButton(const QString& name, const QString& text, QWidget* parent) {
    auto* b = new QPushButton(text, parent);
    b->setObjectName(name);
    b->setAccessibleName(text);
    return b;
}

QLineEdit* makeLineEdit(const QString& object_name, const QString& accessible_name,
                        const QString& placeholder, QWidget* parent) {
    auto* edit = new QLineEdit(parent);
    edit->setObjectName(object_name);
    edit->setAccessibleName(accessible_name);
    edit->setPlaceholderText(placeholder);
    return edit;
}

QWidget* fieldWithUnit(QWidget* field, const QString& unit, QLabel* error, QWidget* parent) {
    auto* box = new QWidget(parent);
    auto* column = new QVBoxLayout(box);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    auto* row = new QHBoxLayout;
    row->addWidget(field, 1);
    if (!unit.isEmpty()) row->addWidget(new QLabel(unit, box));
    column->addLayout(row);
    if (error != nullptr) {
        error->setParent(box);
        column->addWidget(error);
    }
    return box;
}

std::optional<double> parseNumber(const QString& text) {
    const QString t = text.trimmed();
    if (t.isEmpty()) return std::nullopt;
    bool ok = false;
    double v = QLocale().toDouble(t, &ok);
    if (!ok) v = QLocale::c().toDouble(t, &ok);
    if (!ok) return std::nullopt;
    return v;
}

}  // namespace exo::ui
