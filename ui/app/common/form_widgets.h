#pragma once
// Small pieces the forms share: the red message under a field at fault, a field with
// its unit, numbers typed in the user's locale (decimal comma in French) or with a dot.
#include <optional>

#include <QString>

class QLabel;
class QLayout;
class QLineEdit;
class QPushButton;
class QWidget;

namespace exo::ui {

// Hidden until setFieldError() gives it a message; red, word-wrapped, read by screen
// readers with the field. Its line stays kept when hidden, so that the form holds still.
QLabel* makeErrorLabel(const QString& object_name, QWidget* parent);
void setFieldError(QLabel* label, const QString& message);

// A QLineEdit with an objectName, accessible name and placeholder.
// A push button whose accessible name is its text (tests find it by `name`).
QPushButton* makeButton(const QString& name, const QString& text, QWidget* parent);
QLineEdit* makeLineEdit(const QString& object_name, const QString& accessible_name,
                        const QString& placeholder, QWidget* parent);

// The edit and its unit side by side, the error label under them.
QWidget* fieldWithUnit(QWidget* field, const QString& unit, QLabel* error, QWidget* parent);

// None when `text` is empty or not a number.
std::optional<double> parseNumber(const QString& text);

}  // namespace exo::ui
