#include "ui/app/exercises/preset_text.h"

namespace exo::ui {
namespace {

bool isPaper(const db::ExerciseRecord& r) { return r.is_preset && r.exercise.name == "paper"; }

}  // namespace

QString PresetText::note(const db::ExerciseRecord& r) {
    if (isPaper(r))
        return tr("The shoulder and the elbow together, slow and smooth: the study's protocol");
    return QString::fromStdString(r.notes);
}

QString PresetText::source(const db::ExerciseRecord& r) {
    if (isPaper(r))
        return tr(
            "From the study of the adaptive neural network controller: Jebri, Madani, "
            "Djouani and Benallegue 2020, section 5.2");
    return {};
}

}  // namespace exo::ui
