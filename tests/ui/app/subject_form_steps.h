#pragma once
// The steps a test takes on the subject form, as a user would: open it by its button, type
// into a field, fill the fields every subject needs. Shared by the Subjects page's tests and
// the edit path's.
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QString>
#include <QTest>

#include "ui/app/subjects/subject_form_dialog.h"
#include "ui/app/subjects/subjects_page.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {

// Clicks `button` ("addSubjectButton", "editSubjectButton") and waits for the form.
inline SubjectFormDialog* openSubjectForm(UiAppFixture& f, const char* button) {
    QTest::mouseClick(f.find<QPushButton>(QString::fromLatin1(button)), Qt::LeftButton);
    SubjectFormDialog* form = f.window().subjectsPage()->openForm();
    if (form != nullptr && !QTest::qWaitForWindowExposed(form)) return nullptr;
    return form;
}

inline void typeInto(SubjectFormDialog* form, const char* name, const QString& text) {
    auto* edit = form->findChild<QLineEdit*>(QString::fromLatin1(name));
    QVERIFY2(edit != nullptr, name);
    edit->clear();
    QTest::keyClicks(edit, text);
}

// The required fields, valid: code, sex (F, chosen: nothing is preselected), birth year,
// mass and height.
inline void fillRequiredSubjectFields(SubjectFormDialog* form, const QString& code) {
    typeInto(form, "codeEdit", code);
    auto* sex = form->findChild<QComboBox*>(QStringLiteral("sexCombo"));
    QVERIFY(sex != nullptr);
    sex->setCurrentIndex(sex->findData(QStringLiteral("F")));
    typeInto(form, "birthYearEdit", QStringLiteral("1961"));
    typeInto(form, "massEdit", QStringLiteral("72.5"));
    typeInto(form, "heightEdit", QStringLiteral("1.72"));
}

}  // namespace exo::ui::test
