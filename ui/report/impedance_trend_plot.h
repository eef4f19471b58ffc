#pragma once
// The patient's joint impedance over their sessions, one figure of one joint a plot (the
// Subjects page and the progress report draw the same): each fitted session's value with
// its 95 % interval as a whisker, filled for an assessment, hollow for an ordinary session
// (one speed band, wider intervals), grey where the interval is wider than the figure ("not
// reliable"), joined in time order; and, once a day has two
// assessments, the minimal detectable change as a shaded band of baseline ± MDC95 (a point
// outside it has changed by more than the measurement's error). The x axis is the sessions
// in order, labelled with their ids. Paints into any QPainter, like the other plots.
#include <array>
#include <optional>
#include <vector>

#include <QCoreApplication>
#include <QRectF>
#include <QString>
#include <QStringList>

#include "services/report/impedance_trend.h"
#include "ui/plot/axis_range.h"

class QPainter;

namespace exo::ui {

struct ImpedanceTrendPlot {
    Q_DECLARE_TR_FUNCTIONS(exo::ui::ImpedanceTrendPlot)

  public:
    struct Point {
        int session = 0;  // x = session + 1
        double value = 0.0, low = 0.0, high = 0.0;
        bool assessment = false;
        bool reliable = true;  // false: its interval is wider than the figure: drawn grey
    };
    QString title;
    QString label;
    QString unit;
    int decimals = 2;
    int colorIndex = 0;
    std::vector<Point> points;
    int sessionCount = 0;
    QStringList sessionLabels;
    std::optional<double> bandLow, bandHigh;  // baseline ± MDC95
    QString bandLabel;                        // e.g. "MDC ± 0.28"

    // Where the last paint put things, in the painter's coordinates.
    struct Geometry {
        QRectF plotArea;
        AxisRange y;
        std::optional<QRectF> band;
    };
    Geometry paint(QPainter& p, const QRectF& rect) const;
};

// The plot of `quantity` of `joint` (0 shoulder, 1 elbow), in SI units (the range in degrees),
// titled "Shoulder stiffness K" etc.
ImpedanceTrendPlot impedanceTrendPlot(const report::ImpedanceTrend& trend, int joint,
                                      report::ImpedanceQuantity quantity);

// The eight plots in `area`: JointColumns (a page: rows stiffness, damping, reflex gain, range;
// columns shoulder, elbow) or JointRows (a wide screen: a row per joint). Returns each one's
// geometry, [quantity][joint].
enum class ImpedanceTrendLayout { JointColumns, JointRows };
using ImpedanceTrendGeometry =
    std::array<std::array<ImpedanceTrendPlot::Geometry, kJoints>, report::kTrendQuantities>;
ImpedanceTrendGeometry paintImpedanceTrends(QPainter& p, const QRectF& area,
                                            const report::ImpedanceTrend& trend,
                                            ImpedanceTrendLayout layout);

// One line for the therapist above the plots: how many assessments there are and where the
// MDC comes from, or that there is no assessment yet and what to do.
QString impedanceTrendSummary(const report::ImpedanceTrend& trend);

}  // namespace exo::ui
