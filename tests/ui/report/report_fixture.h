#pragma once
// Recorded sessions for the report tests, made quickly: the session service free-running on
// the simulator (a 12 s session records in well under a second), in a temporary database;
// and the poppler tools the tests read the PDFs with.
#include <memory>
#include <string>
#include <vector>

#include <QImage>
#include <QString>
#include <QTemporaryDir>

#include "db/database.h"

namespace exo::ui::test {

class ReportFixture {
  public:
    ReportFixture();
    db::Database& database() { return *database_; }
    QString path(const QString& name) const { return dir_.filePath(name); }
    QString dir() const { return dir_.path(); }

    // A subject: F, 1958, 61.5 kg, 1.62 m.
    void addSubject(const std::string& code);
    // The paper's exercise cut to `seconds`; `injections` e.g. {"estop@2"}.
    std::int64_t record(const std::string& code, double seconds, bool reuse_weights = false,
                        std::vector<std::string> injections = {});
    // The passive stretch assessment of `code`, recorded (kind assessment, its fit stored).
    std::int64_t recordAssessment(const std::string& code,
                                  std::vector<std::string> injections = {});
    // A session a crash left running, with the first `samples` samples of `from`'s log,
    // then marked interrupted the way opening the file does.
    std::int64_t interrupted(std::int64_t from, int samples);

  private:
    QTemporaryDir dir_;
    std::unique_ptr<db::Database> database_;
};

// The PDF's text (pdftotext; -layout keeps table rows on one line). Empty if it failed.
QString pdfText(const QString& pdf, bool layout = false);
int pdfPages(const QString& pdf);
// Page `page` (1-based) rendered at `dpi`.
QImage pdfPage(const QString& pdf, int page, int dpi);
// pdffonts' output.
QString pdfFonts(const QString& pdf);
// Pixels of strong colour (the plot series) inside `rect` (the image's pixels).
int colouredPixels(const QImage& image, const QRect& rect);
bool havePoppler();

}  // namespace exo::ui::test
