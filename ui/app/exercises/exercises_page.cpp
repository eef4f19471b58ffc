#include "ui/app/exercises/exercises_page.h"

#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTableView>
#include <QUndoStack>
#include <QVBoxLayout>

#include "services/records/exercise_records.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/edit_commands.h"
#include "ui/app/common/form_widgets.h"
#include "ui/app/exercises/exercise_editor.h"
#include "ui/app/exercises/exercise_table_model.h"
#include "ui/app/exercises/preset_text.h"
#include "ui/app/exercises/trajectory_preview.h"

namespace exo::ui {
namespace {

QLabel* wrappedLabel(const QString& name, QWidget* parent) {
    auto* l = new QLabel(parent);
    l->setObjectName(name);
    l->setWordWrap(true);
    l->setTextFormat(Qt::PlainText);
    return l;
}

}  // namespace

ExercisesPage::ExercisesPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context), check_(context.device_limits) {
    setObjectName(QStringLiteral("exercisesPage"));
    editor_ = new ExerciseEditor(this);
    connect(editor_, &ExerciseEditor::changed, this, &ExercisesPage::recheck);
    read_only_hint_ = wrappedLabel(QStringLiteral("readOnlyHint"), this);
    preview_ = new TrajectoryPreview(this);
    save_button_ = makeButton(QStringLiteral("saveExerciseButton"), tr("Save exercise"), this);
    connect(save_button_, &QPushButton::clicked, this, &ExercisesPage::save);
    save_status_ = makeErrorLabel(QStringLiteral("saveStatusLabel"), this);

    auto* editor_box = new QGroupBox(tr("Exercise"), this);
    auto* editor_layout = new QVBoxLayout(editor_box);
    editor_layout->addWidget(read_only_hint_);
    editor_layout->addWidget(editor_);
    auto* save_row = new QHBoxLayout;
    save_row->addWidget(save_status_, 1);
    save_row->addWidget(save_button_);
    editor_layout->addLayout(save_row);
    editor_layout->addStretch(1);  // the fields stay at the top, under the hint

    auto* right = new QVBoxLayout;
    right->addWidget(buildCheckPanel());
    right->addWidget(preview_, 1);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(buildLibrary(), 2);
    layout->addWidget(editor_box, 3);
    layout->addLayout(right, 4);
    // The library and the subjects' ranges, after any change (here, an undo, another page).
    connect(&context_.worker, &DatabaseWorker::exercisesChanged, this, &ExercisesPage::refresh);
    connect(&context_.worker, &DatabaseWorker::subjectsChanged, this, &ExercisesPage::refresh);
    refresh();
}

QWidget* ExercisesPage::buildLibrary() {
    model_ = new ExerciseTableModel(this);
    library_ = new QTableView(this);
    library_->setObjectName(QStringLiteral("exerciseTable"));
    library_->setAccessibleName(tr("Exercise library"));
    library_->setModel(model_);
    library_->setSelectionBehavior(QAbstractItemView::SelectRows);
    library_->setSelectionMode(QAbstractItemView::SingleSelection);
    library_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    library_->verticalHeader()->setVisible(false);
    // Every column as wide as its longest entry, names whole: a narrow library scrolls
    // sideways rather than cut a name to "erci...".
    library_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    library_->horizontalHeader()->setStretchLastSection(true);  // no bare strip on the right
    library_->setTextElideMode(Qt::ElideNone);
    library_->setWordWrap(false);
    connect(library_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &ExercisesPage::onLibrarySelection);
    auto* add = makeButton(QStringLiteral("newExerciseButton"), tr("New"), this);
    duplicate_button_ =
        makeButton(QStringLiteral("duplicateExerciseButton"), tr("Duplicate"), this);
    duplicate_button_->setToolTip(tr("An editable copy of the selected exercise"));
    connect(add, &QPushButton::clicked, this, &ExercisesPage::newExercise);
    connect(duplicate_button_, &QPushButton::clicked, this, &ExercisesPage::duplicateExercise);
    auto* box = new QGroupBox(tr("Library"), this);
    auto* l = new QVBoxLayout(box);
    l->addWidget(library_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(add);
    buttons->addWidget(duplicate_button_);
    l->addLayout(buttons);
    return box;
}

QWidget* ExercisesPage::buildCheckPanel() {
    subject_combo_ = new QComboBox(this);
    subject_combo_->setObjectName(QStringLiteral("checkSubjectCombo"));
    subject_combo_->setAccessibleName(tr("Subject to check the exercise against"));
    connect(subject_combo_, &QComboBox::currentIndexChanged, this, &ExercisesPage::recheck);
    check_summary_ = wrappedLabel(QStringLiteral("exerciseCheckSummary"), this);
    QFont bold = check_summary_->font();
    bold.setBold(true);
    check_summary_->setFont(bold);
    check_problems_ = makeErrorLabel(QStringLiteral("exerciseCheckProblems"), this);
    check_problems_->setTextFormat(Qt::PlainText);
    auto* box = new QGroupBox(tr("Check"), this);
    auto* l = new QVBoxLayout(box);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Subject"), box));
    row->addWidget(subject_combo_, 1);
    l->addLayout(row);
    l->addWidget(check_summary_);
    l->addWidget(check_problems_);
    return box;
}

void ExercisesPage::refresh() {
    context_.worker.request<Library>(
        this,
        [](db::Connection& c) {
            DatabaseReads reads(c);
            return Library{reads.exercises(), reads.subjects(false)};
        },
        [this](DbResult<Library> r) {
            if (!r.ok()) {
                setFieldError(save_status_, tr("Could not read the library: %1").arg(r.error));
                return;
            }
            showLibrary(std::move(*r.value));
        });
}

void ExercisesPage::showLibrary(Library library) {
    const QString keep_exercise =
        select_next_.isEmpty() ? currentExerciseName() : std::exchange(select_next_, {});
    const QString keep_subject =
        check_subject_.isEmpty() ? subject_combo_->currentData().toString() : check_subject_;
    {
        const QSignalBlocker block(library_->selectionModel());
        model_->setExercises(std::move(library.exercises));
    }
    subjects_ = std::move(library.subjects);
    {
        const QSignalBlocker block(subject_combo_);
        subject_combo_->clear();
        subject_combo_->addItem(tr("none (the device's range)"), QString());
        for (const auto& s : subjects_) {
            const QString code = QString::fromStdString(s.code);
            subject_combo_->addItem(code, code);
        }
    }
    setCheckSubject(keep_subject);
    if (!editor_->isEditable()) {
        selectExercise(model_->rowOf(keep_exercise) >= 0 ? keep_exercise : QStringLiteral("paper"));
    }
    select_next_.clear();  // this read had it, or it is gone (an undone creation)
    recheck();
    emit refreshed();
}

void ExercisesPage::selectExercise(const QString& name) {
    const int row = model_->rowOf(name);
    if (row < 0) {  // not read yet: once it is
        select_next_ = name;
        return;
    }
    library_->selectionModel()->setCurrentIndex(
        model_->index(row, 0), QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void ExercisesPage::setCheckSubject(const QString& code) {
    const int index = subject_combo_->findData(code);
    subject_combo_->setCurrentIndex(index < 0 ? 0 : index);
    // A subject not read yet (just added, or the library still on its way): once it is.
    check_subject_ = index < 0 ? code : QString();
}

QString ExercisesPage::currentExerciseName() const {
    const QModelIndex index = library_->currentIndex();
    return index.isValid() ? QString::fromStdString(model_->exerciseAt(index.row()).exercise.name)
                           : QString();
}

std::optional<db::Subject> ExercisesPage::checkSubject() const {
    const QString code = subject_combo_->currentData().toString();
    for (const auto& s : subjects_) {
        if (QString::fromStdString(s.code) == code) return s;
    }
    return std::nullopt;
}

void ExercisesPage::onLibrarySelection() {
    const QModelIndex index = library_->currentIndex();
    duplicate_button_->setEnabled(index.isValid());
    if (!index.isValid()) return;
    const db::ExerciseRecord& r = model_->exerciseAt(index.row());
    editor_->setRecord(r, false);
    read_only_hint_->setText(
        r.is_preset ? tr("The paper's protocol is a preset and cannot be changed: duplicate it to "
                         "make your own version.")
                    : tr("Stored exercises stay as the sessions ran them: duplicate one to "
                         "change it."));
    recheck();
    emit exerciseSelected(QString::fromStdString(r.exercise.name));
}

QString ExercisesPage::uniqueName(const QString& base) const {
    QString name = base;
    for (int n = 2; model_->rowOf(name) >= 0; ++n) name = tr("%1 %2").arg(base).arg(n);
    return name;
}

void ExercisesPage::editCopy(db::ExerciseRecord record) {
    library_->selectionModel()->clearCurrentIndex();
    library_->clearSelection();
    record.id = 0;
    record.is_preset = false;
    editor_->setRecord(record, true);
    read_only_hint_->setText(tr("A new exercise: not saved yet."));
    setFieldError(save_status_, {});
    recheck();
}

void ExercisesPage::newExercise() {
    db::ExerciseRecord r;
    r.exercise.name = uniqueName(tr("new exercise")).toStdString();
    r.exercise.duration = 60.0;
    // At rest in the middle of the device's range: valid until the therapist moves it.
    for (size_t j = 0; j < r.exercise.joints.size(); ++j) {
        const auto& l = context_.device_limits[j];
        r.exercise.joints[j] = {(l.position_min + l.position_max) / 2, 0.0, 0.5, 0.0};
    }
    editCopy(r);
}

void ExercisesPage::duplicateExercise() {
    const QModelIndex index = library_->currentIndex();
    if (!index.isValid()) return;
    db::ExerciseRecord r = model_->exerciseAt(index.row());
    r.exercise.name =
        uniqueName(tr("%1 copy").arg(QString::fromStdString(r.exercise.name))).toStdString();
    // A copy of a preset keeps its words and names its source, in the therapist's language.
    if (const QString source = PresetText::source(r); !source.isEmpty())
        r.notes =
            (PresetText::note(r) + QStringLiteral(" (") + source + QLatin1Char(')')).toStdString();
    editCopy(r);
}

void ExercisesPage::recheck() {
    const db::ExerciseRecord r = editor_->record();
    verdict_ = check_.check(r, checkSubject());
    check_summary_->setText(verdict_.summary);
    check_summary_->setStyleSheet(verdict_.motion.isEmpty() ? QStringLiteral("color: #1b5e20;")
                                                            : QStringLiteral("color: #b00020;"));
    QStringList bullets;
    for (const QString& p : verdict_.motion) bullets << QStringLiteral("• ") + p;
    setFieldError(check_problems_, bullets.join(QStringLiteral("\n")));
    if (editor_->isEditable()) {
        editor_->setNameError(verdict_.name);
        editor_->setRampInError(verdict_.ramp_in);
    }
    save_button_->setEnabled(editor_->isEditable() && verdict_.ok());
    save_button_->setToolTip(verdict_.ok() ? QString() : tr("Fix what the check names first"));
    preview_->setExercise(db::runnableExercise(r),
                          narrowedLimits(context_.device_limits, checkSubject()));
}

bool ExercisesPage::save() {
    if (!editor_->isEditable() || saving_) return false;
    save_status_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    recheck();
    if (!verdict_.ok()) {
        setFieldError(save_status_, tr("Not saved: the exercise does not fit. %1")
                                        .arg(verdict_.motion.join(QStringLiteral(" "))));
        return false;
    }
    const db::ExerciseRecord r = editor_->record();
    const DeviceLimits limits = context_.device_limits;
    saving_ = true;
    save_button_->setEnabled(false);
    save_status_->setStyleSheet({});
    setFieldError(save_status_, tr("Saving…"));
    context_.worker.request<Done>(
        this,
        [r, limits, actor = context_.user.actor()](db::Connection& c) {
            records::ExerciseRecords(c, actor).add(r, limits);
            return Done{};
        },
        [this, r, limits](DbResult<Done> result) { onStored(r, limits, result); });
    return true;
}

void ExercisesPage::onStored(const db::ExerciseRecord& r, const DeviceLimits& limits,
                             const DbResult<Done>& result) {
    saving_ = false;
    save_button_->setEnabled(true);
    save_status_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    if (!result.ok()) {
        ExerciseVerdict refused;
        check_.place(result.issues, checkSubject(), refused);
        if (!refused.name.isEmpty()) editor_->setNameError(refused.name);
        setFieldError(save_status_, !refused.name.isEmpty()
                                        ? tr("Not saved.")
                                        : tr("Not saved: %1").arg(result.error));
        emit saveFailed();
        return;
    }
    const QString name = QString::fromStdString(r.exercise.name);
    editor_->setRecord(r, false);  // stored: read-only from now on
    select_next_ = name;
    setFieldError(save_status_, tr("Saved “%1”.").arg(name));
    save_status_->setStyleSheet(QStringLiteral("color: #1b5e20; font-weight: bold;"));
    context_.undo.push(new AddExerciseCommand(context_.worker, context_.user, r, limits));
    context_.worker.announce(DatabaseWorker::Change::Exercises, 0);
    emit saved(name);
}

}  // namespace exo::ui
