#pragma once
// The window's remembered choices, typed, in one place (QSettings behind it): the window's
// geometry, the page that was open, the subject and exercise last chosen, the idle time
// before the lock screen, the language, the database last given with --db, the station's name.
#include <QByteArray>
#include <QSettings>
#include <QString>

namespace exo::ui {

class AppSettings {
  public:
    QByteArray windowGeometry() const;
    void setWindowGeometry(const QByteArray& geometry);
    // The index of the page (tab) open when the window closed; 0 when none was saved.
    int lastPage() const;
    void setLastPage(int index);
    QString subject() const;
    void setSubject(const QString& code);
    QString exercise() const;
    void setExercise(const QString& name);
    // Minutes without input before the window locks (default 15; at least 1).
    double idleLockMinutes() const;
    void setIdleLockMinutes(double minutes);
    // "en", "fr"; empty: the system's.
    QString language() const;
    void setLanguage(const QString& language);
    // The database last given with --db (a file path or a postgresql:// URI); empty: none,
    // the default file.
    QString database() const;
    void setDatabase(const QString& location);
    // The setting station.name: this station's name (empty: none set, the host's name).
    QString stationName() const;
    void setStationName(const QString& name);
    void sync() { settings_.sync(); }

  private:
    QSettings settings_;
};

}  // namespace exo::ui
