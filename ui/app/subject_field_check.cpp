#include "ui/app/subject_field_check.h"

#include <QLocale>
#include <QRegularExpression>

#include "db/db_error.h"
#include "ui/app/units.h"

namespace exo::ui {
namespace {

// A subject the database accepts; one field at a time is replaced by the form's.
db::Subject validBaseline() {
    db::Subject s;
    s.code = "probe";
    s.sex = 'F';
    s.birth_year = 1980;
    s.body_mass_kg = 70.0;
    s.height_m = 1.70;
    return s;
}

void copyField(const db::Subject& from, db::Subject& to, SubjectField field) {
    switch (field) {
        case SubjectField::Code:
            to.code = from.code;
            break;
        case SubjectField::Sex:
            to.sex = from.sex;
            break;
        case SubjectField::BirthYear:
            to.birth_year = from.birth_year;
            break;
        case SubjectField::Mass:
            to.body_mass_kg = from.body_mass_kg;
            break;
        case SubjectField::Height:
            to.height_m = from.height_m;
            break;
        case SubjectField::DominantSide:
            to.dominant_side = from.dominant_side;
            break;
        case SubjectField::RomShoulder:
            to.rom[0] = from.rom[0];
            break;
        case SubjectField::RomElbow:
            to.rom[1] = from.rom[1];
            break;
    }
}

// The "LOW..HIGH" (or "LOW and HIGH") bounds the database names, as shown numbers.
bool bounds(const QString& message, QString& low, QString& high, bool as_number = true) {
    static const QRegularExpression range(
        QStringLiteral(R"((-?\d+(?:\.\d+)?)\s*(?:\.\.|and)\s*(-?\d+(?:\.\d+)?))"));
    const auto m = range.match(message);
    if (!m.hasMatch()) return false;
    low = as_number ? QLocale().toString(m.captured(1).toDouble(), 'g', 6) : m.captured(1);
    high = as_number ? QLocale().toString(m.captured(2).toDouble(), 'g', 6) : m.captured(2);
    return true;
}

constexpr SubjectField kFields[] = {SubjectField::Code,        SubjectField::Sex,
                                    SubjectField::BirthYear,   SubjectField::Mass,
                                    SubjectField::Height,      SubjectField::DominantSide,
                                    SubjectField::RomShoulder, SubjectField::RomElbow};

}  // namespace

std::string SubjectFieldCheck::databaseMessage(const db::Subject& draft, SubjectField field) const {
    db::Subject probe = validBaseline();
    copyField(draft, probe, field);
    try {
        db::validateSubject(probe, limits_);
    } catch (const db::ValidationError& e) {
        return e.what();
    }
    return {};
}

QString SubjectFieldCheck::reword(const db::Subject& draft, SubjectField field,
                                  const QString& db_message) const {
    QString low, high;
    switch (field) {
        case SubjectField::Code:
            if (draft.code.empty()) return tr("Enter a code (1 to 32 characters)");
            if (draft.code.size() > 32) return tr("The code must have at most 32 characters");
            return tr("Use letters, digits, '-' and '_' only: a pseudonymous code, never a name");
        case SubjectField::Sex:
            return tr("Choose F or M");
        case SubjectField::BirthYear:
            if (bounds(db_message, low, high, false))
                return tr("Birth year must be between %1 and %2").arg(low, high);
            break;
        case SubjectField::Mass:
            if (bounds(db_message, low, high))
                return tr("Body mass must be between %1 and %2 kg").arg(low, high);
            break;
        case SubjectField::Height:
            if (bounds(db_message, low, high))
                return tr("Height must be between %1 and %2 m").arg(low, high);
            break;
        case SubjectField::DominantSide:
            return tr("Choose left or right");
        case SubjectField::RomShoulder:
        case SubjectField::RomElbow: {
            const int j = field == SubjectField::RomShoulder ? 0 : 1;
            const db::RangeOfMotion& r = *draft.rom[j];
            if (!(r.min < r.max)) return tr("The minimum must be below the maximum");
            return tr("The range must lie inside the device's range, %1 to %2")
                .arg(formatDegrees(limits_[j].position_min),
                     formatDegrees(limits_[j].position_max));
        }
    }
    return db_message;  // a rule this form does not know yet: the database's own words
}

SubjectFieldErrors SubjectFieldCheck::check(const db::Subject& draft) const {
    SubjectFieldErrors errors;
    for (SubjectField field : kFields) {
        const std::string message = databaseMessage(draft, field);
        if (!message.empty()) {
            errors[field] = reword(draft, field, QString::fromStdString(message));
        }
    }
    return errors;
}

}  // namespace exo::ui
