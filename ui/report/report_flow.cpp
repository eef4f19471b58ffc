#include "ui/report/report_flow.h"

#include <algorithm>
#include <stdexcept>

#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPainter>

#include "ui/plot/plot_style.h"
#include "ui/report/report_document.h"

namespace exo::ui {
namespace {

double mmOn(const QPaintDevice* device, double millimetres) {
    return millimetres * device->logicalDpiY() / 25.4;
}

QFont fontOf(bool title) { return ReportDocument::font(title ? 15.0 : 11.0, true); }

}  // namespace

void ReportFlow::addHeading(const QString& text) {
    items_.push_back({Kind::Heading, text, {}, 0, {}});
}
void ReportFlow::addTitle(const QString& text) { items_.push_back({Kind::Title, text, {}, 0, {}}); }
void ReportFlow::addTable(TextTable table) {
    items_.push_back({Kind::Table, {}, std::make_shared<TextTable>(std::move(table)), 0, {}});
}
void ReportFlow::addBlock(double height_mm, PaintBlock paint) {
    items_.push_back({Kind::Block, {}, {}, height_mm, std::move(paint)});
}
void ReportFlow::addPageBreak() { items_.push_back({Kind::PageBreak, {}, {}, 0, {}}); }
void ReportFlow::addSpace(double height_mm) {
    items_.push_back({Kind::Space, {}, {}, height_mm, {}});
}

double ReportFlow::textHeight(const QPaintDevice* device, const Item& item, double width) const {
    const QFontMetricsF fm(fontOf(item.kind == Kind::Title), device);
    const QRectF box = fm.boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap, item.text);
    return box.height() + mmOn(device, item.kind == Kind::Title ? 3.0 : 2.0);
}

int ReportFlow::plan(const QPaintDevice* device, const QRectF& body) {
    pieces_.clear();
    int page = 1;
    double y = body.top();
    const double w = body.width();
    const auto nextPage = [&] {
        ++page;
        y = body.top();
    };
    for (std::size_t i = 0; i < items_.size(); ++i) {
        const Item& item = items_[i];
        switch (item.kind) {
            case Kind::PageBreak:
                if (y > body.top()) nextPage();
                break;
            case Kind::Space:
                y += mmOn(device, item.height_mm);
                break;
            case Kind::Title:
            case Kind::Heading: {
                // Kept with the start of what follows it.
                double h = textHeight(device, item, w);
                double next = 0.0;
                if (i + 1 < items_.size() && items_[i + 1].kind == Kind::Table) {
                    const TextTable& t = *items_[i + 1].table;
                    next =
                        t.headerHeight(device, w) + (t.rowCount() ? t.rowHeight(device, 0, w) : 0);
                }
                if (y > body.top() && y + h + next > body.bottom()) nextPage();
                if (item.kind == Kind::Heading && y > body.top()) y += mmOn(device, 2.0);
                pieces_.push_back({&item, page, QRectF(body.left(), y, w, h)});
                y += h;
                break;
            }
            case Kind::Table: {
                const TextTable& t = *item.table;
                int first = 0;
                while (first < t.rowCount()) {
                    int n = t.rowsThatFit(device, first, w, body.bottom() - y);
                    if (n == 0 && y > body.top()) {
                        nextPage();
                        continue;
                    }
                    n = std::max(n, 1);  // a row taller than a page is drawn clipped
                    double h = t.headerHeight(device, w);
                    for (int r = first; r < first + n; ++r) h += t.rowHeight(device, r, w);
                    pieces_.push_back({&item, page, QRectF(body.left(), y, w, h), first, n});
                    y += h;
                    first += n;
                    if (first < t.rowCount()) nextPage();
                }
                break;
            }
            case Kind::Block: {
                double h = item.height_mm < 0 ? body.bottom() - y : mmOn(device, item.height_mm);
                if (y > body.top() && y + h > body.bottom() + 0.5) {
                    nextPage();
                    if (item.height_mm < 0) h = body.height();
                }
                pieces_.push_back({&item, page, QRectF(body.left(), y, w, h)});
                y += h;
                break;
            }
        }
    }
    pages_ = page;
    return pages_;
}

ReportFlow::Placed ReportFlow::blockPlacement(int index) const {
    int seen = 0;
    for (const Piece& piece : pieces_) {
        if (piece.item->kind != Kind::Block) continue;
        if (seen++ == index) return {piece.page, piece.rect};
    }
    throw std::out_of_range("ReportFlow: no block " + std::to_string(index));
}

void ReportFlow::paint(ReportDocument& doc) const {
    QPainter& p = doc.painter();
    for (const Piece& piece : pieces_) {
        while (doc.page() < piece.page) doc.newPage();
        const Item& item = *piece.item;
        p.save();
        switch (item.kind) {
            case Kind::Title:
            case Kind::Heading:
                p.setFont(fontOf(item.kind == Kind::Title));
                p.setPen(plot_style::text());
                p.drawText(piece.rect, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, item.text);
                break;
            case Kind::Table: {
                const double y = item.table->paintHeader(p, piece.rect.left(), piece.rect.top(),
                                                         piece.rect.width());
                item.table->paintRows(p, piece.first_row, piece.rows, piece.rect.left(), y,
                                      piece.rect.width());
                break;
            }
            case Kind::Block:
                item.paint(p, piece.rect);
                break;
            case Kind::PageBreak:
            case Kind::Space:
                break;
        }
        p.restore();
    }
    while (doc.page() < pages_) doc.newPage();
}

}  // namespace exo::ui
