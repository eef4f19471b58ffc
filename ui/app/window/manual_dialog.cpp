#include "ui/app/window/manual_dialog.h"

#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "services/session/resource_paths.h"

namespace exo::ui {

QString manualPath() {
    // <prefix>/share/exorehab -> <prefix>/share/doc/exorehab, installed or in the build tree.
    const auto dir = services::resourceDir();
    if (dir.empty()) return {};
    const auto file = dir.parent_path() / "doc" / "exorehab" / "therapist-manual.md";
    return QFile::exists(QString::fromStdString(file.string()))
               ? QString::fromStdString(file.string())
               : QString();
}

void showManual(QWidget* parent) {
    const auto tr = [](const char* s) { return QCoreApplication::translate("ManualDialog", s); };
    auto* dialog = new QDialog(parent);
    dialog->setObjectName(QStringLiteral("manualDialog"));
    dialog->setWindowTitle(tr("ExoRehab: the therapist's manual"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* text = new QTextBrowser(dialog);
    text->setObjectName(QStringLiteral("manualText"));
    text->setOpenExternalLinks(false);
    const QString path = manualPath();
    QFile file(path);
    if (!path.isEmpty() && file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        text->setMarkdown(QString::fromUtf8(file.readAll()));
    } else {
        text->setPlainText(
            tr("The manual is not installed with this copy of ExoRehab (it is "
               "/usr/share/doc/exorehab/therapist-manual.md in the package)."));
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(text);
    layout->addWidget(buttons);
    dialog->resize(720, 600);
    dialog->open();
}

}  // namespace exo::ui
