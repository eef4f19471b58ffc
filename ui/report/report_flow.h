#pragma once
// The pages of a report, planned before they are drawn: headings, tables (split between
// pages with their header repeated), fixed-height blocks (a plot grid, a notice) and
// page breaks flow down the body of each page. plan() says how many pages it takes (the
// footer's "of n"); paint() draws them. Heights are in millimetres for blocks and
// measured on the PDF device for text.
#include <functional>
#include <memory>
#include <vector>

#include <QRectF>
#include <QString>

#include "ui/report/text_table.h"

class QPainter;
class QPaintDevice;

namespace exo::ui {

class ReportDocument;

class ReportFlow {
  public:
    using PaintBlock = std::function<void(QPainter&, const QRectF&)>;

    void addHeading(const QString& text);
    // A title on top of a page (larger than a heading).
    void addTitle(const QString& text);
    void addTable(TextTable table);
    // `height_mm` of the body's width; `height_mm` < 0: the rest of the page.
    void addBlock(double height_mm, PaintBlock paint);
    void addPageBreak();
    void addSpace(double height_mm);

    // Pages the flow takes in `body` on `device`.
    int plan(const QPaintDevice* device, const QRectF& body);
    // Draws the planned pages into `doc` (started with plan()'s count).
    void paint(ReportDocument& doc) const;
    // Where plan() put block `index` (in the order added among blocks): page (1-based), rect.
    struct Placed {
        int page = 0;
        QRectF rect;
    };
    Placed blockPlacement(int index) const;

  private:
    enum class Kind { Title, Heading, Table, Block, PageBreak, Space };
    struct Item {
        Kind kind;
        QString text;
        std::shared_ptr<TextTable> table;
        double height_mm = 0.0;
        PaintBlock paint;
    };
    struct Piece {
        const Item* item;
        int page;
        QRectF rect;
        int first_row = 0;
        int rows = 0;
    };
    double textHeight(const QPaintDevice* device, const Item& item, double width) const;

    std::vector<Item> items_;
    std::vector<Piece> pieces_;
    int pages_ = 0;
};

}  // namespace exo::ui
