#include "ui/report/controller_text.h"

namespace exo::ui {

QString ControllerText::name(std::string_view kind) {
    if (kind == "nn-itsm") return tr("Adaptive neural network (NN-ITSM)");
    if (kind == "berghuis") return tr("Robust adaptive (Berghuis)");
    if (kind == "berghuis-known") return tr("Robust, fixed model (Berghuis)");
    if (kind == "slotine-li") return tr("Adaptive model (Slotine-Li)");
    if (kind == "pd") return tr("Fixed gains (PD)");
    if (kind == "assessment-pd") return tr("Assessment (fixed gains, learns nothing)");
    return QString::fromUtf8(kind.data(), static_cast<qsizetype>(kind.size()));
}

QString ControllerText::explanation(std::string_view kind) {
    if (kind == "nn-itsm")
        return tr(
            "Learns the patient's arm during the session, and the next session can start "
            "from what it learned: the default.");
    if (kind == "berghuis")
        return tr(
            "Adapts a model of the arm and stays robust to what the model misses; for "
            "comparison.");
    if (kind == "berghuis-known")
        return tr("Follows the arm's model as it is, robust to what it misses; for comparison.");
    if (kind == "slotine-li")
        return tr("Adapts the parameters of a model of the arm; for comparison.");
    if (kind == "pd")
        return tr(
            "A fixed spring and damper towards the target, with the arm's weight "
            "carried; learns nothing.");
    if (kind == "assessment-pd")
        return tr(
            "Moves the arm slowly through its range to measure its stiffness; learns "
            "nothing.");
    return {};
}

}  // namespace exo::ui
