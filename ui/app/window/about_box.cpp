#include "ui/app/window/about_box.h"

#include <QCoreApplication>
#include <QFile>
#include <QMessageBox>
#include <QRegularExpression>
#include <QStringList>

#include "ui/app/window/app_icon.h"

namespace exo::ui {
namespace {

// The SOUP entries' names, in the order of docs/safety/soup.yaml (":/about/soup.yaml").
QStringList soupNames() {
    QFile file(QStringLiteral(":/about/soup.yaml"));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
    const QString text = QString::fromUtf8(file.readAll());
    static const QRegularExpression entry(QStringLiteral("^  - name: (.+)$"),
                                          QRegularExpression::MultilineOption);
    QStringList names;
    for (auto it = entry.globalMatch(text); it.hasNext();) names << it.next().captured(1).trimmed();
    return names;
}

}  // namespace

QString aboutText() {
    const auto tr = [](const char* s) { return QCoreApplication::translate("AboutBox", s); };
    QString html = QStringLiteral("<h3>ExoRehab</h3><p>%1</p>")
                       .arg(QCoreApplication::applicationVersion().toHtmlEscaped());
    html += QStringLiteral("<p>%1</p>")
                .arg(tr("Passive-motion rehabilitation sessions on a 2-DOF upper-limb "
                        "exoskeleton."));
    html += QStringLiteral("<p>%1</p>")
                .arg(tr("The licence of ExoRehab itself is not decided yet: until it is, this "
                        "copy is for evaluation within the project."));
    html += QStringLiteral("<p>%1</p>")
                .arg(tr("Built with Qt %1, used under the GNU Lesser General Public License "
                        "version 3 (LGPL-3.0): Qt's libraries are linked dynamically and may be "
                        "replaced by the user; Qt's source is available from "
                        "https://download.qt.io and from Debian.")
                         .arg(QString::fromLatin1(qVersion())));
    const QStringList soup = soupNames();
    if (!soup.isEmpty()) {
        html +=
            QStringLiteral("<p>%1</p><ul>")
                .arg(tr(
                    "The other software this build relies on (its SOUP list), each under its own "
                    "licence, shipped by Debian with its notices in "
                    "/usr/share/doc/<package>/copyright:"));
        for (const QString& name : soup)
            html += QStringLiteral("<li>%1</li>").arg(name.toHtmlEscaped());
        html += QStringLiteral("</ul>");
    }
    return html;
}

void showAboutBox(QWidget* parent) {
    auto* box = new QMessageBox(parent);
    box->setObjectName(QStringLiteral("aboutBox"));
    box->setWindowTitle(QCoreApplication::translate("AboutBox", "About ExoRehab"));
    box->setIconPixmap(applicationIcon().pixmap(64, 64));
    box->setTextFormat(Qt::RichText);
    box->setText(aboutText());
    box->setStandardButtons(QMessageBox::Close);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();  // not exec(): the window (and its EMERGENCY STOP) stays live
}

}  // namespace exo::ui
