#pragma once
// Audit (administrators only): the audit trail, newest first, filtered by subject, user and
// a first day; "Verify chain" walks the hash chain and says in plain words whether it holds,
// or the first row that does not. Read through the database worker, again on every change
// the worker announces while the page is in view.
#include <QString>
#include <QWidget>

#include "ui/app/common/app_context.h"

class QCheckBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;

namespace exo::ui {

class AuditTableModel;

class AuditPage : public QWidget {
    Q_OBJECT
  public:
    explicit AuditPage(AppContext& context, QWidget* parent = nullptr);

    void refresh();
    void verify();
    AuditTableModel* model() const { return model_; }

  signals:
    void refreshed();
    void verified(bool ok);

  protected:
    void showEvent(QShowEvent* event) override;

  private:
    void changed();  // a change was announced

    AppContext& context_;
    AuditTableModel* model_ = nullptr;
    QTableView* table_ = nullptr;
    QLineEdit* subject_ = nullptr;
    QLineEdit* user_ = nullptr;
    QCheckBox* since_on_ = nullptr;
    QDateEdit* since_ = nullptr;
    QPushButton* verify_ = nullptr;
    QLabel* result_ = nullptr;
    QLabel* error_ = nullptr;
    bool stale_ = true;
};

}  // namespace exo::ui
