#include "ui/report/report_document.h"

#include <stdexcept>

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>

#include "ui/plot/plot_style.h"

namespace exo::ui {
namespace {

constexpr double kMargin = 15.0;  // mm
constexpr double kHeader = 10.0;  // mm
constexpr double kFooter = 8.0;   // mm

std::runtime_error unwritable(const QString& path, const QString& why) {
    return std::runtime_error(QStringLiteral("cannot write the PDF file '%1': %2 (choose a file "
                                             "in a folder you can write to)")
                                  .arg(path, why)
                                  .toStdString());
}

}  // namespace

QFont ReportDocument::font(double points, bool bold) {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(points);
    f.setBold(bold);
    return f;
}

ReportDocument::ReportDocument(const QString& path, const QString& title,
                               const QString& subject_code)
    : path_(path),
      title_(title),
      subject_(subject_code),
      made_at_(QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))) {
    if (path.isEmpty()) throw std::invalid_argument("no PDF file name given");
    if (QFileInfo(path).isDir()) throw unwritable(path, QStringLiteral("it is a folder"));
    file_ = std::make_unique<QSaveFile>(path);
    if (!file_->open(QIODevice::WriteOnly)) throw unwritable(path, file_->errorString());
    writer_ = std::make_unique<QPdfWriter>(file_.get());
    writer_->setResolution(kResolution);
    writer_->setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                       QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
    writer_->setTitle(title + QStringLiteral(" · ") + subject_code);
    writer_->setCreator(QStringLiteral("ExoRehab"));
    painter_ = std::make_unique<QPainter>();
    if (!painter_->begin(writer_.get())) {
        file_->cancelWriting();
        throw unwritable(path, QStringLiteral("the PDF writer did not start"));
    }
    painter_->setRenderHint(QPainter::Antialiasing, true);
    painter_->setRenderHint(QPainter::TextAntialiasing, true);
    body_ = bodyAt(kResolution);
}

QRectF ReportDocument::bodyAt(double dpi) {
    const auto at = [dpi](double millimetres) { return millimetres * dpi / 25.4; };
    const QSizeF a4 = QPageSize(QPageSize::A4).size(QPageSize::Millimeter);
    return QRectF(at(kMargin), at(kMargin + kHeader), at(a4.width() - 2 * kMargin),
                  at(a4.height() - 2 * kMargin - kHeader - kFooter));
}

const QPaintDevice* ReportDocument::device() const { return writer_.get(); }

void ReportDocument::start(int page_count) {
    page_count_ = page_count;
    frame();
}

ReportDocument::~ReportDocument() {
    // Not finished: an exception is on its way. Nothing is left at the path.
    if (painter_ && painter_->isActive()) painter_->end();
    if (file_) file_->cancelWriting();
}

double ReportDocument::mm(double millimetres) const { return millimetres * kResolution / 25.4; }

void ReportDocument::newPage() {
    if (page_ >= page_count_) {
        throw std::logic_error("ReportDocument: more pages than planned (" +
                               std::to_string(page_count_) + ")");
    }
    writer_->newPage();
    ++page_;
    frame();
}

void ReportDocument::frame() {
    QPainter& p = *painter_;
    const double left = mm(kMargin);
    const double right = writer_->width() - mm(kMargin);
    const double top = mm(kMargin);
    p.save();
    p.setPen(plot_style::text());
    p.setFont(font(10.0, true));
    const QRectF header(left, top, right - left, mm(kHeader - 3.0));
    p.drawText(header, Qt::AlignLeft | Qt::AlignVCenter, title_);
    p.drawText(header, Qt::AlignRight | Qt::AlignVCenter,
               QCoreApplication::translate("exo::ui::ReportDocument", "Subject %1").arg(subject_));
    p.setPen(QPen(plot_style::frame(), mm(0.3)));
    p.drawLine(QPointF(left, header.bottom() + mm(1)), QPointF(right, header.bottom() + mm(1)));
    const double bottom = writer_->height() - mm(kMargin);
    const QRectF footer(left, bottom - mm(kFooter - 3.0), right - left, mm(kFooter - 3.0));
    p.drawLine(QPointF(left, footer.top() - mm(1)), QPointF(right, footer.top() - mm(1)));
    p.setPen(plot_style::mutedText());
    p.setFont(font(8.0));
    p.drawText(footer, Qt::AlignLeft | Qt::AlignVCenter,
               QCoreApplication::translate("exo::ui::ReportDocument", "ExoRehab · made %1 · %2")
                   .arg(made_at_, subject_));
    p.drawText(footer, Qt::AlignRight | Qt::AlignVCenter,
               QCoreApplication::translate("exo::ui::ReportDocument", "Page %1 of %2")
                   .arg(page_)
                   .arg(page_count_));
    p.restore();
}

void ReportDocument::finish() {
    if (page_ != page_count_) {
        throw std::logic_error("ReportDocument: " + std::to_string(page_) + " pages of " +
                               std::to_string(page_count_) + " planned");
    }
    if (!painter_->end()) throw unwritable(path_, QStringLiteral("the PDF writer failed"));
    painter_.reset();
    writer_.reset();  // flushes the PDF into the file
    if (!file_->commit()) throw unwritable(path_, file_->errorString());
    file_.reset();
}

}  // namespace exo::ui
