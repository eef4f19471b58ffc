#pragma once
// The Session page's result of a passive stretch assessment (issue 21), beside the plots once
// it has ended: per joint the fitted stiffness, damping, rest angle, reflex gain and threshold
// with their 95 % intervals in SI and clinical units (N·m/° beside N·m/rad), the fit's R² and
// catch angle; or, in plain words, why the joint could not be fitted.
#include <array>
#include <optional>

#include <QFrame>

#include "core/math/types.h"
#include "db/impedance_repository.h"

class QGridLayout;
class QLabel;

namespace exo::ui {

class ImpedanceResultCard : public QFrame {
    Q_OBJECT
  public:
    explicit ImpedanceResultCard(QWidget* parent = nullptr);

    // Shows the fit of session `session_id`; none: the estimate could not be made (`error`).
    void showResult(std::int64_t session_id, const std::optional<db::StoredImpedance>& fit,
                    const QString& error = {});
    void clear();  // hidden
    // The words shown for one joint (tests read them).
    QString jointText(int joint) const;

  private:
    QLabel* title_ = nullptr;
    std::array<QLabel*, kJoints> joint_titles_{};
    std::array<QGridLayout*, kJoints> tables_{};
    std::array<QLabel*, kJoints> fit_lines_{};
};

}  // namespace exo::ui
