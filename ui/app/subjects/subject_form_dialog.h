#pragma once
// Add or edit one subject. Each field's fault is shown in red under that field, in
// the form's words; nothing is stored until every field is right.
#include <functional>
#include <map>

#include <QDialog>

#include "ui/app/common/database_worker.h"
#include "ui/app/subjects/subject_field_check.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace exo::ui {

class SubjectFormDialog : public QDialog {
    Q_OBJECT
  public:
    // How the store answers: on the GUI thread, once the write is done or refused.
    using Reply = std::function<void(DbResult<Done>)>;
    // Sends the subject to be stored (add or update), without waiting; calls the reply.
    using Store = std::function<void(const db::Subject&, Reply)>;

    // `existing`: edit it (its code is the key and stays); none: a new subject.
    SubjectFormDialog(const std::array<JointLimits, kJoints>& device_limits, Store store,
                      const std::optional<db::Subject>& existing, QWidget* parent = nullptr);

    // Validates every field, shows the faults next to them; when there are none, sends
    // the subject to be stored and shows "Saving…" until the store answers: then it
    // accepts (emitting `saved`) or shows the refusal on its field. Returns whether it
    // sent the subject.
    bool save();
    bool saving() const { return saving_; }

  signals:
    void saved(const QString& code);
    void saveFailed(const QString& message);

  private:
    struct RomEdits {
        QLineEdit* min = nullptr;
        QLineEdit* max = nullptr;
        QLabel* error = nullptr;
    };

    void buildForm(const std::optional<db::Subject>& existing);
    QWidget* romRow(int joint);
    void fill(const db::Subject& s);
    // The draft and the faults of typing (empty or non-numeric fields).
    db::Subject draft(SubjectFieldErrors& typing) const;
    // The faults of typing and of the rules, typing first.
    SubjectFieldErrors currentErrors() const;
    void showErrors(const SubjectFieldErrors& errors);
    void recheckShownErrors();
    void onStored(const db::Subject& s, const DbResult<Done>& r);

    SubjectFieldCheck check_;
    Store store_;
    bool editing_ = false;
    bool saving_ = false;
    QLineEdit* code_ = nullptr;
    QComboBox* sex_ = nullptr;
    QLineEdit* birth_year_ = nullptr;
    QLineEdit* mass_ = nullptr;
    QLineEdit* height_ = nullptr;
    QComboBox* side_ = nullptr;
    std::array<RomEdits, kJoints> rom_{};
    QPlainTextEdit* notes_ = nullptr;
    std::map<SubjectField, QLabel*> errors_;
    QLabel* form_error_ = nullptr;
    QPushButton* save_button_ = nullptr;
};

}  // namespace exo::ui
