#include "ui/app/window/app_settings.h"

namespace exo::ui {
namespace {

const QString kGeometry = QStringLiteral("window/geometry");
const QString kPage = QStringLiteral("window/page");
const QString kSubject = QStringLiteral("choices/subject");
const QString kExercise = QStringLiteral("choices/exercise");
const QString kLanguage = QStringLiteral("ui/language");
const QString kDatabase = QStringLiteral("database/location");
const QString kStationName = QStringLiteral("station.name");  // as the README names it
const QString kIdleLock = QStringLiteral("security/idle_lock_minutes");
constexpr double kDefaultIdleLockMinutes = 15.0;

}  // namespace

QByteArray AppSettings::windowGeometry() const { return settings_.value(kGeometry).toByteArray(); }
void AppSettings::setWindowGeometry(const QByteArray& g) { settings_.setValue(kGeometry, g); }
int AppSettings::lastPage() const { return settings_.value(kPage, 0).toInt(); }
void AppSettings::setLastPage(int index) { settings_.setValue(kPage, index); }
QString AppSettings::subject() const { return settings_.value(kSubject).toString(); }
void AppSettings::setSubject(const QString& code) { settings_.setValue(kSubject, code); }
QString AppSettings::exercise() const { return settings_.value(kExercise).toString(); }
void AppSettings::setExercise(const QString& name) { settings_.setValue(kExercise, name); }
double AppSettings::idleLockMinutes() const {
    bool ok = false;
    const double m = settings_.value(kIdleLock, kDefaultIdleLockMinutes).toDouble(&ok);
    return ok && m >= 1.0 ? m : kDefaultIdleLockMinutes;  // a bad value never disables it
}
void AppSettings::setIdleLockMinutes(double minutes) { settings_.setValue(kIdleLock, minutes); }
QString AppSettings::language() const { return settings_.value(kLanguage).toString(); }
void AppSettings::setLanguage(const QString& language) { settings_.setValue(kLanguage, language); }
QString AppSettings::database() const { return settings_.value(kDatabase).toString(); }
void AppSettings::setDatabase(const QString& location) { settings_.setValue(kDatabase, location); }
QString AppSettings::stationName() const { return settings_.value(kStationName).toString(); }
void AppSettings::setStationName(const QString& name) { settings_.setValue(kStationName, name); }

}  // namespace exo::ui
