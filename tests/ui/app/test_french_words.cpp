// Every page and both PDF reports in French: no English word from the kept list below, no
// table header cut. Over a real database with a subject, an exercise and recorded sessions
// (free-running on the simulator, as the report tests record them), the window reopened in
// French; each page shown in turn and every visible text read (labels, buttons, group
// titles, combo items, tab names, table headers and cells), then the reports' text
// (pdftotext).
#include <set>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QStyle>
#include <QTabWidget>
#include <QTableView>
#include <QTest>
#include <QTextDocumentFragment>

#include "core/config/controller_factory.h"
#include "core/model/plant_params.h"
#include "db/subject_repository.h"
#include "report_fixture.h"
#include "services/report/progress_report_data.h"
#include "services/report/session_report_data.h"
#include "services/session/session_service.h"
#include "ui/app/history/history_page.h"
#include "ui/app/window/translation.h"
#include "ui/report/progress_report.h"
#include "ui/report/session_report.h"
#include "ui_app_fixture.h"

namespace exo::ui::test {
namespace {

// English words a French screen or report must not show. Kept short and unambiguous:
// none is also a French word ("on", "pause", "minute", "table", "signal" are left out).
const std::set<QString>& englishWords() {
    static const std::set<QString> words = {
        QStringLiteral("right"), QStringLiteral("left"), QStringLiteral("to"),
        QStringLiteral("memory"), QStringLiteral("locked"), QStringLiteral("pinned"),
        QStringLiteral("priority"), QStringLiteral("the"), QStringLiteral("of"),
        QStringLiteral("and"), QStringLiteral("with"), QStringLiteral("from"),
        QStringLiteral("weights"), QStringLiteral("learned"), QStringLiteral("yes"),
        QStringLiteral("none"), QStringLiteral("samples"), QStringLiteral("stopped"),
        QStringLiteral("running"), QStringLiteral("idle"), QStringLiteral("seconds"),
        QStringLiteral("elbow"), QStringLiteral("shoulder"), QStringLiteral("torque"),
        QStringLiteral("error"), QStringLiteral("session"), QStringLiteral("subject"),
        QStringLiteral("exercise"), QStringLiteral("completed"), QStringLiteral("aborted"),
        QStringLiteral("warm"), QStringLiteral("start"), QStringLiteral("stop"),
        QStringLiteral("not"), QStringLiteral("when"), QStringLiteral("which"),
        // French, but read beside "Masse corporelle" as the body's weight: the learned
        // weights are "paramètres appris".
        QStringLiteral("poids"),
        // Stored keys shown as they are ("nn-itsm", "sim") rather than named.
        QStringLiteral("itsm"), QStringLiteral("sim")};
    return words;
}

// The exercise's stored parameters as the report lists them ("shoulder: {A: 0.31, ...}"):
// configuration keys, not words (the engineering appendix's, issue 31 item 1).
bool isParameterLine(const QString& line) {
    static const QRegularExpression key(QStringLiteral("^\\s*[a-z_][a-z0-9_]*: "));
    return key.match(line).hasMatch();
}

// What is the user's, not the application's: codes, names, paths, stored texts.
QString withoutData(QString text) {
    for (const char* data : {"P-0042", "paper", "five-seconds", "SCHED_FIFO", "NN-ITSM"})
        text.remove(QString::fromLatin1(data));
    return text;
}

// "where: word in «text»" for each English word in `text`, and each decimal point (French
// writes 6,2 s).
QStringList englishIn(const QString& where, const QString& text) {
    QStringList found;
    static const QRegularExpression point(QStringLiteral("\\b[0-9]+\\.[0-9]+\\b"));
    if (const auto m = point.match(withoutData(text)); m.hasMatch())
        found << QStringLiteral("%1: \"%2\" in «%3»").arg(where, m.captured(), text.simplified());
    static const QRegularExpression split(QStringLiteral("[^\\p{L}]+"));
    for (const QString& word : withoutData(text).split(split, Qt::SkipEmptyParts)) {
        if (englishWords().count(word.toLower()) != 0)
            found << QStringLiteral("%1: \"%2\" in «%3»").arg(where, word, text.simplified());
    }
    return found;
}

QString plain(const QLabel* label) {
    return label->textFormat() == Qt::PlainText || !Qt::mightBeRichText(label->text())
               ? label->text()
               : QTextDocumentFragment::fromHtml(label->text()).toPlainText();
}

// Every text `root` shows now (its visible children's).
QStringList shownTexts(QWidget* root, const QString& page) {
    QStringList out;
    const auto add = [&](const QWidget* w, const QString& text) {
        if (!text.trimmed().isEmpty())
            out << QStringLiteral("%1 %2\t%3").arg(page, w->objectName(), text);
    };
    for (QWidget* w : root->findChildren<QWidget*>()) {
        if (!w->isVisibleTo(root->window())) continue;
        if (auto* l = qobject_cast<QLabel*>(w)) add(w, plain(l));
        if (auto* b = qobject_cast<QAbstractButton*>(w)) add(w, b->text());
        if (auto* g = qobject_cast<QGroupBox*>(w)) add(w, g->title());
        if (auto* e = qobject_cast<QLineEdit*>(w)) add(w, e->placeholderText());
        if (auto* c = qobject_cast<QComboBox*>(w)) {
            for (int i = 0; i < c->count(); ++i) add(w, c->itemText(i));
        }
        if (auto* t = qobject_cast<QTabWidget*>(w)) {
            for (int i = 0; i < t->count(); ++i) add(w, t->tabText(i));
        }
        if (auto* v = qobject_cast<QTableView*>(w); v != nullptr && v->model() != nullptr) {
            const QAbstractItemModel* m = v->model();
            for (int c = 0; c < m->columnCount(); ++c) {
                if (v->isColumnHidden(c)) continue;
                add(w, m->headerData(c, Qt::Horizontal).toString());
                for (int r = 0; r < m->rowCount(); ++r) add(w, m->index(r, c).data().toString());
            }
        }
    }
    return out;
}

// Each visible header section narrower than its words.
QStringList cutHeaders(QWidget* root, const QString& page) {
    QStringList cut;
    for (QTableView* v : root->findChildren<QTableView*>()) {
        if (!v->isVisibleTo(root->window()) || v->model() == nullptr) continue;
        const QHeaderView* h = v->horizontalHeader();
        const int margin = 2 * h->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, h);
        for (int c = 0; c < h->count(); ++c) {
            if (h->isSectionHidden(c)) continue;
            const QString text = v->model()->headerData(c, Qt::Horizontal).toString();
            int need = 0;
            for (const QString& line : text.split(QLatin1Char('\n')))
                need = std::max(need, h->fontMetrics().horizontalAdvance(line));
            if (h->sectionSize(c) < need + margin)
                cut << QStringLiteral("%1 %2: \"%3\" %4 px of %5")
                           .arg(page, v->objectName(), text)
                           .arg(h->sectionSize(c))
                           .arg(need + margin);
        }
    }
    return cut;
}

std::int64_t record(db::Database& database, double seconds, std::vector<std::string> inject = {}) {
    services::RunRequest base;
    base.duration = seconds;
    const auto stored = services::resolveStoredRun(database, "P-0042", "paper", base);
    auto controller = makeController(stored.run.config, stored.run.plant);
    services::SessionOptions options;
    options.command = "test";
    options.injections = std::move(inject);
    services::SessionControl control;
    return services::runRecordedSession(database, stored, db::WeightsChoice::reuse(true),
                                        *controller, options, control)
        .recorded.session_id;
}

}  // namespace

class FrenchWordsTests : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase() { fixture_.tearDown(); }
    void everyPageIsInFrenchWithWholeHeaders();
    void theReportsAreInFrench();

  private:
    UiAppFixture fixture_;
    std::int64_t completed_ = 0;
};

void FrenchWordsTests::initTestCase() {
    fixture_.setUp();
    QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
    db::Subject s;
    s.code = "P-0042";
    s.sex = 'F';
    s.birth_year = 1958;
    s.body_mass_kg = 61.5;
    s.height_m = 1.62;
    s.dominant_side = "right";
    db::SubjectRepository(fixture_.database().connection()).add(s, PlantParams{}.limits);
    addFiveSecondExercise(fixture_.database(), fixture_.context().device_limits);
    completed_ = record(fixture_.database(), 4.0);
    record(fixture_.database(), 4.0, {"estop@2"});  // weights reused, then an e-stop
    fixture_.reopenWindow();
    fixture_.window().resize(1366, 768);
    fixture_.window().show();
}

void FrenchWordsTests::everyPageIsInFrenchWithWholeHeaders() {
    QTabWidget* pages = fixture_.window().pages();
    QStringList english;
    QStringList cut;
    for (int i = 0; i < pages->count(); ++i) {
        pages->setCurrentIndex(i);
        if (auto* history = qobject_cast<HistoryPage*>(pages->widget(i))) {
            history->refresh();
            fixture_.settle();
            // A session open: its summary line, plots and events are read too.
            QVERIFY(history->openSession(completed_));
            auto* status = fixture_.find<QLabel>(QStringLiteral("historyStatusLabel"));
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("échantillons")),
                                     30000);
        }
        fixture_.settle();
        QApplication::processEvents();
        const QString page = pages->tabText(i);
        const QStringList texts = shownTexts(pages->widget(i), page);
        qInfo("%s: %lld texts", qPrintable(page), static_cast<long long>(texts.size()));
        if (qEnvironmentVariableIsSet("EXO_SHOW_TEXTS")) qInfo("%s", qPrintable(texts.join('\n')));
        QVERIFY2(texts.size() > 5, qPrintable(page));  // the walk reads the page
        for (const QString& line : texts) {
            const QString where = line.section(QLatin1Char('\t'), 0, 0);
            english << englishIn(where, line.section(QLatin1Char('\t'), 1));
        }
        cut << cutHeaders(pages->widget(i), page);
    }
    english.removeDuplicates();
    QVERIFY2(english.isEmpty(), qPrintable(english.join(QLatin1Char('\n'))));
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QLatin1Char('\n'))));
}

void FrenchWordsTests::theReportsAreInFrench() {
    if (!havePoppler()) QSKIP("poppler-utils (pdftotext) are not installed");
    const QString session = fixture_.dir() + QStringLiteral("/session.pdf");
    writeSessionReport(report::loadSessionReportData(fixture_.database(), completed_), session);
    const QString progress = fixture_.dir() + QStringLiteral("/progress.pdf");
    writeProgressReport(report::loadProgressReportData(fixture_.database(), "P-0042"), progress);
    QStringList english;
    for (const QString& pdf : {session, progress}) {
        const QString text = pdfText(pdf, true);
        QVERIFY2(!text.isEmpty(), qPrintable(pdf));
        for (const QString& line : text.split(QLatin1Char('\n'))) {
            if (!isParameterLine(line))
                english << englishIn(pdf.section(QLatin1Char('/'), -1), line);
        }
    }
    english.removeDuplicates();
    QVERIFY2(english.isEmpty(), qPrintable(english.join(QLatin1Char('\n'))));
    const QString words = pdfText(session).simplified();
    QVERIFY2(words.contains(QStringLiteral("Côté dominant: droit")), qPrintable(words.left(3000)));
}

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("ExoRehab"));
    QCoreApplication::setApplicationName(QStringLiteral("exorehab-tests"));
    exo::ui::test::FrenchWordsTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_french_words.moc"
