#pragma once
// One trend over a subject's sessions, on the plot component: a value per session (one
// series per joint, or one), the x axis the sessions in order (labelled with their ids),
// each session's point marked: filled when it started from learned weights, hollow when it
// started from zero; a session that did not complete is crossed out and left out of the
// line. Paints into any QPainter, like the other plots.
#include <optional>
#include <vector>

#include <QRectF>
#include <QString>
#include <QStringList>

class QPainter;

namespace exo::ui {

struct TrendSeries {
    QString name;
    std::vector<std::optional<double>> values;  // one per session; absent: no point
    int colorIndex = 0;
};

struct TrendPlot {
    QString title;
    QString label;
    QString unit;
    int decimals = 2;
    double minimumSpan = 0.1;
    std::vector<TrendSeries> series;
    std::vector<bool> warm;        // per session
    std::vector<bool> unfinished;  // per session: aborted, interrupted (crossed out)
    QStringList sessionLabels;

    // Returns the plot's frame (its axes' rectangle) in the painter's coordinates.
    QRectF paint(QPainter& p, const QRectF& rect) const;
    bool isUnfinished(int session) const;
};

}  // namespace exo::ui
