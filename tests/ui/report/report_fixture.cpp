#include "report_fixture.h"

#include <QColor>
#include <QProcess>
#include <QStandardPaths>

#include "core/config/controller_factory.h"
#include "db/session_repository.h"
#include "db/statement.h"
#include "db/subject_repository.h"
#include "db/telemetry_log.h"
#include "services/impedance/session_impedance.h"
#include "services/impedance/stored_assessment.h"
#include "services/session/session_service.h"

namespace exo::ui::test {

ReportFixture::ReportFixture() {
    database_ =
        std::make_unique<db::Database>(dir_.filePath(QStringLiteral("r.sqlite")).toStdString());
}

void ReportFixture::addSubject(const std::string& code) {
    db::Subject s;
    s.code = code;
    s.sex = 'F';
    s.birth_year = 1958;
    s.body_mass_kg = 61.5;
    s.height_m = 1.62;
    db::SubjectRepository(database_->connection()).add(s, PlantParams{}.limits);
}

std::int64_t ReportFixture::record(const std::string& code, double seconds, bool reuse_weights,
                                   std::vector<std::string> injections) {
    services::RunRequest base;
    base.duration = seconds;
    const auto stored = services::resolveStoredRun(*database_, code, "paper", base);
    auto controller = makeController(stored.run.config, stored.run.plant);
    services::SessionOptions options;
    options.command = "test";
    options.injections = std::move(injections);
    services::SessionControl control;
    const auto r = services::runRecordedSession(
        *database_, stored, db::WeightsChoice::reuse(reuse_weights), *controller, options, control);
    return r.recorded.session_id;
}

std::int64_t ReportFixture::recordAssessment(const std::string& code,
                                             std::vector<std::string> injections) {
    const auto stored = services::resolveStoredAssessment(*database_, code, {});
    auto controller = makeController(stored.run.config, stored.run.plant);
    services::SessionOptions options;
    options.command = "test";
    options.injections = std::move(injections);
    services::SessionControl control;
    const auto r = services::runRecordedSessionAndEstimate(
        *database_, stored, db::WeightsChoice::reuse(false), *controller, options, control);
    return r.recorded.session_id;
}

std::int64_t ReportFixture::interrupted(std::int64_t from, int samples) {
    db::Connection& c = database_->connection();
    const db::SessionRecord source = db::SessionRepository(c).get(from);
    db::SessionStart start;
    start.subject_id = source.subject_id;
    start.exercise_name = source.exercise_name;
    start.exercise_snapshot = source.exercise_snapshot;
    start.controller_kind = source.controller_kind;
    start.config_snapshot = source.config_snapshot;
    start.backend = source.backend;
    const std::int64_t id = db::SessionRepository(c).begin(start);
    auto log = db::TelemetryLogReader(c).readAll(from);
    log.resize(std::min<std::size_t>(log.size(), static_cast<std::size_t>(samples)));
    db::TelemetryLogWriter writer(c, id);
    for (std::size_t i = 0; i < log.size(); i += 1000) {
        writer.appendChunk(std::span(log).subspan(i, std::min<std::size_t>(1000, log.size() - i)));
    }
    // The owner is gone (as after a crash): opening the file marks the session interrupted.
    c.prepare("UPDATE session SET owner_pid = NULL WHERE id = ?").bind(1, id).run();
    db::markRunningSessionsInterrupted(c);
    return id;
}

namespace {

QByteArray runTool(const QString& tool, const QStringList& args) {
    const QString exe = QStandardPaths::findExecutable(tool);
    if (exe.isEmpty()) return {};
    QProcess p;
    p.start(exe, args);
    if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
    return p.readAllStandardOutput();
}

}  // namespace

bool havePoppler() {
    return !QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty() &&
           !QStandardPaths::findExecutable(QStringLiteral("pdftoppm")).isEmpty();
}

QString pdfText(const QString& pdf, bool layout) {
    QStringList args;
    if (layout) args << QStringLiteral("-layout");
    args << pdf << QStringLiteral("-");
    return QString::fromUtf8(runTool(QStringLiteral("pdftotext"), args));
}

int pdfPages(const QString& pdf) {
    const QString info = QString::fromUtf8(runTool(QStringLiteral("pdfinfo"), {pdf}));
    for (const QString& line : info.split('\n')) {
        if (line.startsWith(QStringLiteral("Pages:"))) return line.mid(6).trimmed().toInt();
    }
    return -1;
}

QImage pdfPage(const QString& pdf, int page, int dpi) {
    const QByteArray png = runTool(
        QStringLiteral("pdftoppm"),
        {QStringLiteral("-f"), QString::number(page), QStringLiteral("-l"), QString::number(page),
         QStringLiteral("-r"), QString::number(dpi), QStringLiteral("-png"), pdf});
    return QImage::fromData(png, "PNG");
}

QString pdfFonts(const QString& pdf) {
    return QString::fromUtf8(runTool(QStringLiteral("pdffonts"), {pdf}));
}

int colouredPixels(const QImage& image, const QRect& rect) {
    int n = 0;
    const QRect r = rect.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y) {
        for (int x = r.left(); x <= r.right(); ++x) {
            const QColor c = image.pixelColor(x, y);
            // The series' colours are saturated; frame, grid and text are grey.
            if (c.hsvSaturation() > 80 && c.value() > 60) ++n;
        }
    }
    return n;
}

}  // namespace exo::ui::test
