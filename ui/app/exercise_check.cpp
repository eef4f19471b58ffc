#include "ui/app/exercise_check.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "db/db_error.h"
#include "ui/app/units.h"

namespace exo::ui {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Limits that accept everything: a probe sets one bound and asks core about it alone.
std::array<JointLimits, kJoints> openLimits() {
    std::array<JointLimits, kJoints> l{};
    for (auto& j : l) j = {-kInf, kInf, kInf, kInf};
    return l;
}

bool refuses(const Exercise& e, const std::array<JointLimits, kJoints>& limits) {
    try {
        validateExercise(e, limits);
    } catch (const std::invalid_argument&) {
        return true;
    }
    return false;
}

QString coreMessage(const Exercise& e, const std::array<JointLimits, kJoints>& limits) {
    try {
        validateExercise(e, limits);
    } catch (const std::invalid_argument& ex) {
        return QString::fromUtf8(ex.what());
    }
    return {};
}

QString rate(double value, int decimals) { return formatNumber(value, decimals); }

}  // namespace

std::array<JointLimits, kJoints> narrowedLimits(const std::array<JointLimits, kJoints>& device,
                                                const std::optional<db::Subject>& subject) {
    std::array<JointLimits, kJoints> limits = device;
    if (!subject) return limits;
    for (size_t j = 0; j < limits.size(); ++j) {
        if (!subject->rom[j]) continue;
        limits[j].position_min = subject->rom[j]->min;
        limits[j].position_max = subject->rom[j]->max;
    }
    return limits;
}

QString ExerciseCheck::jointName(int joint) { return joint == 0 ? tr("Shoulder") : tr("Elbow"); }

void ExerciseCheck::checkJoint(const Exercise& e, int j,
                               const std::array<JointLimits, kJoints>& limits,
                               const std::optional<db::Subject>& subject, QStringList& out) const {
    const auto ju = static_cast<size_t>(j);
    const JointLimits& lim = limits[ju];
    const JointSinusoid& s = e.joints[ju];
    const bool subject_range = subject && subject->rom[ju].has_value();
    const QString who = subject_range ? QString::fromStdString(subject->code) : QString();
    Exercise motion = e;
    motion.start_position.reset();  // the start is probed on its own below

    auto probe = [&](const Exercise& ex, auto set) {
        auto l = openLimits();
        set(l[ju]);
        return refuses(ex, l);
    };
    const bool low = probe(motion, [&](JointLimits& l) { l.position_min = lim.position_min; });
    const bool high = probe(motion, [&](JointLimits& l) { l.position_max = lim.position_max; });
    if (high) {
        const QString reach = formatDegrees(s.A + std::fabs(s.B));
        const QString end = formatDegrees(lim.position_max);
        out << (subject_range ? tr("%1: the exercise reaches %2 but %3's allowed range ends at %4.")
                                    .arg(jointName(j), reach, who, end)
                              : tr("%1: the exercise reaches %2 but the device's range ends at %3.")
                                    .arg(jointName(j), reach, end));
    }
    if (low) {
        const QString reach = formatDegrees(s.A - std::fabs(s.B));
        const QString start = formatDegrees(lim.position_min);
        out << (subject_range
                    ? tr("%1: the exercise goes down to %2 but %3's allowed range starts at %4.")
                          .arg(jointName(j), reach, who, start)
                    : tr("%1: the exercise goes down to %2 but the device's range starts at %3.")
                          .arg(jointName(j), reach, start));
    }
    if (probe(motion, [&](JointLimits& l) { l.velocity_max = lim.velocity_max; })) {
        const double v = std::fabs(s.B) * s.omega;
        out << tr("%1: the peak speed is %2 rad/s (%3°/s), above the device's speed limit of "
                  "%4 rad/s (%5°/s). Lower the amplitude B or the frequency omega.")
                   .arg(jointName(j), rate(v, 2), rate(toDegrees(v), 0), rate(lim.velocity_max, 2),
                        rate(toDegrees(lim.velocity_max), 0));
    }
    if (probe(motion, [&](JointLimits& l) { l.acceleration_max = lim.acceleration_max; })) {
        const double a = std::fabs(s.B) * s.omega * s.omega;
        out << tr("%1: the peak acceleration is %2 rad/s², above the device's acceleration "
                  "limit of %3 rad/s². Lower the frequency omega or the amplitude B.")
                   .arg(jointName(j), rate(a, 2), rate(lim.acceleration_max, 2));
    }
    if (!low && !high && e.start_position && probe(e, [&](JointLimits& l) {
            l.position_min = lim.position_min;
            l.position_max = lim.position_max;
        })) {
        const QString q0 = formatDegrees((*e.start_position)[j]);
        const QString range =
            tr("%1 to %2").arg(formatDegrees(lim.position_min), formatDegrees(lim.position_max));
        out << (subject_range ? tr("%1: the start position %2 is outside %3's allowed range (%4).")
                                    .arg(jointName(j), q0, who, range)
                              : tr("%1: the start position %2 is outside the device's range (%3).")
                                    .arg(jointName(j), q0, range));
    }
}

void ExerciseCheck::checkRecordFields(const db::ExerciseRecord& record, ExerciseVerdict& v) const {
    // The database's own rules for the name and the ramp-in, each on a record whose
    // motion is surely valid (at rest in the middle of the device's range).
    db::ExerciseRecord still = record;
    for (int j = 0; j < kJoints; ++j) {
        const auto& l = device_[static_cast<size_t>(j)];
        still.exercise.joints[static_cast<size_t>(j)] = {(l.position_min + l.position_max) / 2, 0.0,
                                                         0.0, 0.0};
    }
    still.exercise.start_position.reset();
    auto refusedBy = [&](const db::ExerciseRecord& r) {
        try {
            db::validateExerciseRecord(r, device_);
        } catch (const db::ValidationError&) {
            return true;
        }
        return false;
    };
    db::ExerciseRecord name_probe = still;
    name_probe.exercise.duration = 10.0;
    name_probe.ramp_in_s = 0.0;
    if (refusedBy(name_probe)) v.name = tr("Give the exercise a name of 1 to 64 characters.");
    db::ExerciseRecord ramp_probe = still;
    ramp_probe.exercise.name = "probe";
    if (refusedBy(ramp_probe)) {
        v.ramp_in = tr("The ramp-in must be at least 0 s and shorter than the duration (%1 s).")
                        .arg(formatNumber(record.exercise.duration, 1));
    }
}

ExerciseVerdict ExerciseCheck::check(const db::ExerciseRecord& record,
                                     const std::optional<db::Subject>& subject) const {
    ExerciseVerdict v;
    checkRecordFields(record, v);
    const Exercise e = db::runnableExercise(record);  // with the record's ramp-in
    // Duration or a non-finite number: core refuses whatever the limits; say it as core does.
    if (refuses(e, openLimits())) {
        v.motion << coreMessage(e, openLimits());
        v.summary = tr("The exercise cannot be checked until its numbers are valid.");
        return v;
    }
    const std::array<JointLimits, kJoints> limits = narrowedLimits(device_, subject);
    for (int j = 0; j < kJoints; ++j) checkJoint(e, j, limits, subject, v.motion);
    // A rule core has and the probes above did not name: core's own words.
    if (v.motion.isEmpty() && refuses(e, limits)) v.motion << coreMessage(e, limits);

    const QString against =
        subject ? tr("%1's allowed range").arg(QString::fromStdString(subject->code))
                : tr("the device's range (no subject chosen)");
    v.summary = v.motion.isEmpty()
                    ? tr("Fits %1 and the device's speed and acceleration limits.").arg(against)
                    : tr("Does not fit %1 or the device's limits:").arg(against);
    return v;
}

}  // namespace exo::ui
