#pragma once
// On the Session page, before Start: whether real-time scheduling is in effect for this
// login and, if not, what to do (read again each time the page is shown: a login's limits do
// not change while it runs, but the words follow the language).
#include <QLabel>

namespace exo::ui {

class RealtimeNotice : public QLabel {
    Q_OBJECT
  public:
    explicit RealtimeNotice(QWidget* parent = nullptr);
    void refresh();
    bool inEffect() const { return in_effect_; }

  protected:
    void showEvent(QShowEvent* event) override;

  private:
    bool in_effect_ = false;
};

}  // namespace exo::ui
