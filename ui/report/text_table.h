#pragma once
// A table of text for the reports: columns with a share of the width and an alignment,
// an optional header row, cells that wrap. Rows are measured before they are painted, so
// a report plans its pages (how many rows fit) before it draws any. Device units.
#include <vector>

#include <QColor>
#include <QFont>
#include <QString>
#include <QStringList>

class QPainter;
class QPaintDevice;

namespace exo::ui {

class TextTable {
  public:
    struct Column {
        QString title;
        double share = 1.0;  // of the table's width, relative to the others
        Qt::Alignment align = Qt::AlignLeft;
    };

    TextTable(std::vector<Column> columns, QFont font, QFont header_font);

    // `muted`: drawn in grey (a figure that is not reliable).
    void addRow(QStringList cells, bool marked = false, bool muted = false);
    // Marked rows get a frame in this colour too (a notice that must not be missed).
    void setMarkFrame(const QColor& color) { mark_frame_ = color; }
    int rowCount() const { return static_cast<int>(rows_.size()); }
    bool hasHeader() const;

    // Heights on `device` for a table `width` wide.
    double headerHeight(const QPaintDevice* device, double width) const;
    double rowHeight(const QPaintDevice* device, int row, double width) const;
    // How many rows from `first` fit in `height` under the header.
    int rowsThatFit(const QPaintDevice* device, int first, double width, double height) const;

    // Paint at (x, y); each returns the y under what it painted.
    double paintHeader(QPainter& p, double x, double y, double width) const;
    double paintRows(QPainter& p, int first, int count, double x, double y, double width) const;
    // The header, then every row.
    double paint(QPainter& p, double x, double y, double width) const;

  private:
    struct Row {
        QStringList cells;
        bool marked;  // drawn on a tinted background (a warm start, an abort)
        bool muted;   // drawn in grey
    };
    double cellPadding(const QPaintDevice* device) const;
    std::vector<double> widths(double width) const;
    double heightOf(const QPaintDevice* device, const QStringList& cells, const QFont& font,
                    double width) const;
    double paintCells(QPainter& p, const QStringList& cells, const QFont& font, double x, double y,
                      double width, double height, bool muted = false) const;

    std::vector<Column> columns_;
    QFont font_;
    QFont header_font_;
    std::vector<Row> rows_;
    QColor mark_frame_;  // invalid: no frame
};

}  // namespace exo::ui
