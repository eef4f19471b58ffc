#pragma once
// A controller named by what it does, for the therapist (issue 31): the Session page's picker
// and its one-line explanation, History, the audit and the reports. The paper's name stays in
// brackets, so an engineer still recognises it; an unknown kind is shown as stored.
#include <string_view>

#include <QCoreApplication>
#include <QString>

namespace exo::ui {

class ControllerText {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::ControllerText)
  public:
    // "Adaptive neural network (NN-ITSM)"
    static QString name(std::string_view kind);
    // One line: what it does for the patient ("learns the patient's arm ...: the default").
    static QString explanation(std::string_view kind);
};

}  // namespace exo::ui
