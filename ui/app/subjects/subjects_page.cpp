#include "ui/app/subjects/subjects_page.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTabWidget>
#include <QTableView>
#include <QUndoStack>
#include <QVBoxLayout>

#include "services/records/subject_records.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/accounts/role_gate.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/edit_commands.h"
#include "ui/app/common/form_widgets.h"
#include "ui/app/history/history_table_model.h"
#include "ui/app/impedance/impedance_trend_panel.h"
#include "ui/app/subjects/subject_form_dialog.h"
#include "ui/app/subjects/subject_table_model.h"
#include "ui/app/subjects/weights_history_model.h"

namespace exo::ui {
namespace {

QWidget* titled(const QString& title, QWidget* content, QWidget* parent) {
    auto* box = new QGroupBox(title, parent);
    auto* l = new QVBoxLayout(box);
    l->addWidget(content);
    return box;
}

}  // namespace

SubjectsPage::SubjectsPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("subjectsPage"));
    model_ = new SubjectTableModel(this);
    proxy_ = new QSortFilterProxyModel(this);
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(SubjectTableModel::SortRole);
    proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    proxy_->setFilterKeyColumn(-1);  // search every column (code, notes shown, ranges...)
    sessions_ = new HistoryTableModel(this);
    weights_ = new WeightsHistoryModel(this);

    search_ = makeLineEdit(QStringLiteral("subjectSearch"), tr("Search subjects"),
                           tr("Search by code, year, side..."), this);
    search_->setClearButtonEnabled(true);
    connect(search_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);
    show_archived_ = new QCheckBox(tr("Show archived"), this);
    show_archived_->setObjectName(QStringLiteral("showArchivedCheck"));
    show_archived_->setAccessibleName(tr("Show archived subjects"));
    connect(show_archived_, &QCheckBox::toggled, this, &SubjectsPage::refresh);
    auto* add = makeButton(QStringLiteral("addSubjectButton"), tr("Add subject..."), this);
    edit_button_ = makeButton(QStringLiteral("editSubjectButton"), tr("Edit..."), this);
    archive_button_ = makeButton(QStringLiteral("archiveSubjectButton"), tr("Archive"), this);
    connect(add, &QPushButton::clicked, this, &SubjectsPage::addSubject);
    connect(edit_button_, &QPushButton::clicked, this, &SubjectsPage::editSubject);
    connect(archive_button_, &QPushButton::clicked, this, &SubjectsPage::toggleArchived);

    table_ = makeTable(QStringLiteral("subjectTable"), tr("Subjects"));
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(SubjectTableModel::Code, Qt::AscendingOrder);
    // The columns share the width, so the table does not look empty on the right.
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &SubjectsPage::onSelectionChanged);
    connect(table_, &QTableView::doubleClicked, this, &SubjectsPage::editSubject);

    auto* session_table =
        makeTable(QStringLiteral("subjectSessionTable"), tr("Sessions of the subject"));
    session_table->setModel(sessions_);
    // The History page's model and columns; the subject and the backend go without saying here.
    session_table->setColumnHidden(HistoryTableModel::Subject, true);
    session_table->setColumnHidden(HistoryTableModel::Backend, true);
    auto* weights_table =
        makeTable(QStringLiteral("subjectWeightsTable"), tr("Learned weights of the subject"));
    weights_table->setModel(weights_);
    history_title_ = new QLabel(this);
    history_title_->setObjectName(QStringLiteral("subjectHistoryTitle"));
    QFont bold = history_title_->font();
    bold.setBold(true);
    history_title_->setFont(bold);
    read_error_ = makeErrorLabel(QStringLiteral("subjectReadError"), this);

    auto* tools = new QHBoxLayout;
    tools->addWidget(search_, 1);
    tools->addWidget(show_archived_);
    tools->addSpacing(12);
    tools->addWidget(add);
    tools->addWidget(edit_button_);
    tools->addWidget(archive_button_);
    auto* history = new QHBoxLayout;
    history->addWidget(titled(tr("Sessions"), session_table, this), 3);
    history->addWidget(titled(tr("Learned weights"), weights_table, this), 2);
    // The history and the joint impedance (issue 21) share the lower half, one tab each.
    impedance_ = new ImpedanceTrendPanel(context_, this);
    auto* lower = new QTabWidget(this);
    lower->setObjectName(QStringLiteral("subjectHistoryTabs"));
    auto* history_tab = new QWidget(lower);
    history_tab->setLayout(history);
    lower->addTab(history_tab, tr("Sessions and learned weights"));
    lower->addTab(impedance_, tr("Joint impedance"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(tools);
    layout->addWidget(read_error_);
    layout->addWidget(table_, 2);
    layout->addWidget(history_title_);
    layout->addWidget(lower, 3);
    // Every change, from this page, an undo or another page, comes back as a signal.
    connect(&context_.worker, &DatabaseWorker::subjectsChanged, this, &SubjectsPage::refresh);
    connect(&context_.user, &CurrentUser::changed, this, &SubjectsPage::onSelectionChanged);
    auto historyOf = [this](qint64 subject_id) {
        const db::Subject* s = currentSubject();
        if (s != nullptr && (subject_id == 0 || subject_id == s->id)) refreshHistory();
    };
    connect(&context_.worker, &DatabaseWorker::sessionsChanged, this, historyOf);
    connect(&context_.worker, &DatabaseWorker::weightsChanged, this, historyOf);
    refresh();
}

QTableView* SubjectsPage::makeTable(const QString& name, const QString& accessible) {
    auto* t = new QTableView(this);
    t->setObjectName(name);
    t->setAccessibleName(accessible);
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->setSelectionMode(QAbstractItemView::SingleSelection);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setAlternatingRowColors(true);
    t->verticalHeader()->setVisible(false);
    t->horizontalHeader()->setStretchLastSection(true);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return t;
}

void SubjectsPage::refresh() {
    const bool archived = show_archived_->isChecked();
    context_.worker.request<std::vector<db::Subject>>(
        this, [archived](db::Connection& c) { return DatabaseReads(c).subjects(archived); },
        [this](DbResult<std::vector<db::Subject>> r) {
            const QString keep =
                select_next_.isEmpty() ? currentSubjectCode() : std::exchange(select_next_, {});
            if (!r.ok()) {
                setFieldError(read_error_, tr("Could not read the subjects: %1").arg(r.error));
                return;
            }
            setFieldError(read_error_, {});
            {
                const QSignalBlocker block(table_->selectionModel());
                model_->setSubjects(std::move(*r.value));
            }
            if (!keep.isEmpty()) selectSubject(keep);
            select_next_.clear();  // this read had it, or it is gone (archived, undone)
            onSelectionChanged();
            emit refreshed();
        });
}

void SubjectsPage::refreshHistory() {
    const db::Subject* s = currentSubject();
    if (s == nullptr) return;
    const std::int64_t id = s->id;
    context_.worker.request<SubjectHistory>(
        this, [id](db::Connection& c) { return DatabaseReads(c).history(id); },
        [this, id](DbResult<SubjectHistory> r) {
            const db::Subject* now = currentSubject();
            if (now == nullptr || now->id != id) return;  // another subject meanwhile
            if (!r.ok()) {
                setFieldError(read_error_, tr("Could not read the history: %1").arg(r.error));
                return;
            }
            sessions_->setSessions(std::move(r.value->sessions));
            weights_->setWeights(std::move(r.value->weights));
            emit historyShown(QString::fromStdString(now->code));
        });
}

void SubjectsPage::selectSubject(const QString& code) {
    const int row = model_->rowOf(code);
    if (row < 0) {  // not read yet (the window just opened, or just added): once it is
        select_next_ = code;
        return;
    }
    const QModelIndex index = proxy_->mapFromSource(model_->index(row, 0));
    if (!index.isValid()) return;  // filtered out by the search
    table_->selectionModel()->setCurrentIndex(
        index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

const db::Subject* SubjectsPage::currentSubject() const {
    const QModelIndex index = proxy_->mapToSource(table_->currentIndex());
    if (!index.isValid()) return nullptr;
    return &model_->subjectAt(index.row());
}

QString SubjectsPage::currentSubjectCode() const {
    const db::Subject* s = currentSubject();
    return s ? QString::fromStdString(s->code) : QString();
}

void SubjectsPage::onSelectionChanged() {
    const db::Subject* s = currentSubject();
    edit_button_->setEnabled(s != nullptr);
    gateByRole(archive_button_, context_.user, accounts::Permission::ArchiveSubjects, s != nullptr);
    archive_button_->setText(s && s->archived ? tr("Unarchive") : tr("Archive"));
    archive_button_->setAccessibleName(archive_button_->text());
    if (s == nullptr) {
        shown_history_ = 0;
        history_title_->setText(
            model_->rowCount() == 0 && !show_archived_->isChecked()
                ? tr("No subjects yet: use \"Add subject...\" to register the first one.")
                : tr("Select a subject to see their sessions and learned weights."));
        sessions_->setSessions({});
        weights_->setWeights({});
        impedance_->showSubject(0);
        emit subjectSelected({});
        return;
    }
    history_title_->setText(tr("History of %1").arg(QString::fromStdString(s->code)));
    if (s->id != shown_history_) {  // stale rows go at once; the new ones follow
        sessions_->setSessions({});
        weights_->setWeights({});
    }
    shown_history_ = s->id;
    refreshHistory();
    impedance_->showSubject(s->id);
    emit subjectSelected(QString::fromStdString(s->code));
}

void SubjectsPage::addSubject() { openFormFor(std::nullopt); }

void SubjectsPage::editSubject() {
    if (const db::Subject* s = currentSubject()) openFormFor(*s);
}

void SubjectsPage::openFormFor(const std::optional<db::Subject>& existing) {
    auto store = [this, existing](const db::Subject& s, SubjectFormDialog::Reply reply) {
        const DeviceLimits limits = context_.device_limits;
        const bool editing = existing.has_value();
        context_.worker.request<Done>(
            this,
            [s, limits, editing, actor = context_.user.actor()](db::Connection& c) {
                records::SubjectRecords repo(c, actor);
                if (editing) {
                    repo.update(s, limits);
                } else {
                    repo.add(s, limits);
                }
                return Done{};
            },
            [this, s, existing, limits, reply](DbResult<Done> r) {
                if (r.ok()) {
                    select_next_ = QString::fromStdString(s.code);
                    if (existing) {
                        context_.undo.push(new EditSubjectCommand(context_.worker, context_.user,
                                                                  *existing, s, limits));
                    } else {
                        context_.undo.push(
                            new AddSubjectCommand(context_.worker, context_.user, s, limits));
                    }
                    context_.worker.announce(DatabaseWorker::Change::Subjects,
                                             existing ? existing->id : 0);
                }
                reply(std::move(r));
            });
    };
    form_ = new SubjectFormDialog(context_.device_limits, store, existing, this);
    form_->setAttribute(Qt::WA_DeleteOnClose);
    connect(form_, &QObject::destroyed, this, [this, f = form_] {
        if (form_ == f) form_ = nullptr;
    });
    form_->open();
}

void SubjectsPage::toggleArchived() {
    const db::Subject* s = currentSubject();
    if (s == nullptr || !context_.user.may(accounts::Permission::ArchiveSubjects)) return;
    const std::string code = s->code;
    const bool archived = !s->archived;
    const std::int64_t id = s->id;
    archive_button_->setEnabled(false);
    setFieldError(read_error_, {});
    context_.worker.request<Done>(
        this,
        [code, archived, actor = context_.user.actor()](db::Connection& c) {
            records::SubjectRecords(c, actor).setArchived(code, archived);
            return Done{};
        },
        [this, code, archived, id](DbResult<Done> r) {
            gateByRole(archive_button_, context_.user, accounts::Permission::ArchiveSubjects,
                       currentSubject() != nullptr);
            if (!r.ok()) {
                setFieldError(read_error_, tr("Not changed: %1").arg(r.error));
                return;
            }
            context_.undo.push(
                new ArchiveSubjectCommand(context_.worker, context_.user, code, archived));
            context_.worker.announce(DatabaseWorker::Change::Subjects, id);
        });
}

}  // namespace exo::ui
