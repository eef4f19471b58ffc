#pragma once
// A page that is not built yet (Session, History): it says so in words, and offers
// nothing that would pretend to work. The lead replaces it with the real page.
#include <QWidget>

namespace exo::ui {

class PlaceholderPage : public QWidget {
    Q_OBJECT
  public:
    PlaceholderPage(const QString& object_name, const QString& title, const QString& text,
                    QWidget* parent = nullptr);
};

}  // namespace exo::ui
