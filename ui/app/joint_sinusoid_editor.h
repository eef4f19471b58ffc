#pragma once
// One joint's sinusoid q_d = A + B sin(omega t + phi), typed in degrees and rad/s.
#include <QGroupBox>

#include "core/exercise/exercise.h"

class QDoubleSpinBox;

namespace exo::ui {

class JointSinusoidEditor : public QGroupBox {
    Q_OBJECT
  public:
    // `key`: "shoulder" or "elbow", the prefix of the fields' objectNames.
    JointSinusoidEditor(const QString& key, const QString& title, QWidget* parent = nullptr);

    void setSinusoid(const JointSinusoid& s);
    JointSinusoid sinusoid() const;  // in rad and rad/s
    void setEditable(bool editable);

  signals:
    void changed();

  private:
    QDoubleSpinBox* addField(const QString& object_name, const QString& label,
                             const QString& accessible, const QString& suffix, double lo, double hi,
                             int decimals, const QString& help);

    QDoubleSpinBox* a_ = nullptr;
    QDoubleSpinBox* b_ = nullptr;
    QDoubleSpinBox* omega_ = nullptr;
    QDoubleSpinBox* phi_ = nullptr;
};

}  // namespace exo::ui
