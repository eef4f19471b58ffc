#pragma once
// One joint's sinusoid q_d = A + B sin(omega t + phi), typed in degrees and rad/s; its speed
// shown beside as the period in seconds and the cycles a minute.
#include <QGroupBox>

#include "core/exercise/exercise.h"

class QDoubleSpinBox;
class QLabel;

namespace exo::ui {

class JointSinusoidEditor : public QGroupBox {
    Q_OBJECT
  public:
    // `key`: "shoulder" or "elbow", the prefix of the fields' objectNames.
    JointSinusoidEditor(const QString& key, const QString& title, QWidget* parent = nullptr);

    void setSinusoid(const JointSinusoid& s);
    JointSinusoid sinusoid() const;  // in rad and rad/s
    void setEditable(bool editable);
    QString periodText() const;  // "one cycle every 15.7 s (3.8 a minute)"

  signals:
    void changed();

  private:
    void showPeriod();
    QDoubleSpinBox* addField(const QString& object_name, const QString& label,
                             const QString& accessible, const QString& suffix, double lo, double hi,
                             int decimals, const QString& help);

    QDoubleSpinBox* a_ = nullptr;
    QDoubleSpinBox* b_ = nullptr;
    QDoubleSpinBox* omega_ = nullptr;
    QDoubleSpinBox* phi_ = nullptr;
    QLabel* period_ = nullptr;
};

}  // namespace exo::ui
