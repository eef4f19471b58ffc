#pragma once
// A PDF report being written: A4 portrait at 300 dpi, QPdfWriter + QPainter (vectors,
// fonts embedded as subsets), each page framed the same way: the report's title and the
// subject's code at the top, "Page i of n" and the time it was made at the bottom. The
// file is a QSaveFile: nothing appears at `path` unless finish() succeeds, so a failed
// report leaves no partial file. Lay out in device units; mm() converts.
#include <memory>

#include <QFont>
#include <QRectF>
#include <QString>

class QPainter;
class QPdfWriter;
class QSaveFile;

namespace exo::ui {

class ReportDocument {
  public:
    // Throws std::runtime_error naming `path` when it cannot be written.
    ReportDocument(const QString& path, const QString& title, const QString& subject_code);
    ~ReportDocument();
    ReportDocument(const ReportDocument&) = delete;
    ReportDocument& operator=(const ReportDocument&) = delete;

    QPainter& painter() { return *painter_; }
    // Measure on this (a plan before any page is drawn), then start() with the page count.
    const QPaintDevice* device() const;
    void start(int page_count);
    double mm(double millimetres) const;
    // The area inside the margins, the header and the footer.
    QRectF body() const { return body_; }
    // The same in device units of a page at `dpi` (tests find the plots' frames with it).
    static QRectF bodyAt(double dpi);
    static constexpr int kResolution = 300;
    // Ends the current page and frames the next one. Throws when more than page_count.
    void newPage();
    int page() const { return page_; }
    // Ends the document and puts the file in place; throws std::runtime_error on failure.
    void finish();

    // The report's fonts (point sizes; DejaVu Sans is installed with the application).
    static QFont font(double points, bool bold = false);

  private:
    void frame();

    QString path_;
    QString title_;
    QString subject_;
    QString made_at_;
    int page_count_ = 0;
    int page_ = 1;
    std::unique_ptr<QSaveFile> file_;
    std::unique_ptr<QPdfWriter> writer_;
    std::unique_ptr<QPainter> painter_;
    QRectF body_;
};

}  // namespace exo::ui
