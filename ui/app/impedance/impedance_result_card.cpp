#include "ui/app/impedance/impedance_result_card.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "ui/report/impedance_text.h"

namespace exo::ui {

namespace {

constexpr int kFigureRows = 5;

void clearGrid(QGridLayout* grid) {
    while (QLayoutItem* item = grid->takeAt(0)) {
        delete item->widget();
        delete item;
    }
}

}  // namespace

ImpedanceResultCard::ImpedanceResultCard(QWidget* parent) : QFrame(parent) {
    setObjectName(QStringLiteral("impedanceResultCard"));
    setAccessibleName(tr("Assessment result"));
    setFrameShape(QFrame::StyledPanel);
    title_ = new QLabel(this);
    title_->setObjectName(QStringLiteral("impedanceResultTitle"));
    title_->setWordWrap(true);
    QFont f = title_->font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    f.setBold(true);
    title_->setFont(f);
    auto* joints = new QHBoxLayout;
    for (int j = 0; j < kJoints; ++j) {
        auto* column = new QVBoxLayout;
        auto* name = new QLabel(this);
        QFont b = name->font();
        b.setBold(true);
        name->setFont(b);
        joint_titles_[static_cast<std::size_t>(j)] = name;
        auto* grid = new QGridLayout;
        grid->setHorizontalSpacing(14);
        tables_[static_cast<std::size_t>(j)] = grid;
        auto* fit = new QLabel(this);
        fit->setObjectName(j == 0 ? QStringLiteral("impedanceShoulderFit")
                                  : QStringLiteral("impedanceElbowFit"));
        fit->setWordWrap(true);
        fit_lines_[static_cast<std::size_t>(j)] = fit;
        column->addWidget(name);
        column->addLayout(grid);
        column->addWidget(fit);
        column->addStretch(1);
        joints->addLayout(column, 1);
    }
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addLayout(joints);
    clear();
}

void ImpedanceResultCard::clear() {
    for (QGridLayout* grid : tables_) clearGrid(grid);
    for (QLabel* l : fit_lines_) l->clear();
    hide();
}

void ImpedanceResultCard::showResult(std::int64_t session_id,
                                     const std::optional<db::StoredImpedance>& fit,
                                     const QString& error) {
    clear();
    title_->setText(
        tr("Passive stretch assessment #%1: the arm's joint impedance").arg(session_id));
    for (int j = 0; j < kJoints; ++j) {
        const auto ju = static_cast<std::size_t>(j);
        joint_titles_[ju]->setText(ImpedanceText::jointName(j));
        QGridLayout* grid = tables_[ju];
        if (!fit) {
            fit_lines_[ju]->setText(tr("No estimate: %1").arg(error));
            continue;
        }
        const db::StoredJointImpedance& joint = fit->joints[ju];
        // The range reached at the end-feel torque, fitted or not (a joint too stiff for a fit).
        const QString range = ImpedanceText::range(joint);
        const auto with_range = [&range](const QString& text) {
            return range.isEmpty() ? text : text + QLatin1Char('\n') + range;
        };
        if (!joint.fitted) {
            fit_lines_[ju]->setText(with_range(ImpedanceText::notFitted(joint)));
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            auto* h = new QLabel(ImpedanceText::tableHeader(c), this);
            h->setStyleSheet(QStringLiteral("color: #555;"));
            grid->addWidget(h, 0, c);
        }
        const auto rows = ImpedanceText::figureRows(joint);
        const auto unreliable = ImpedanceText::rowsNotReliable(joint);
        for (int r = 0; r < kFigureRows && r < static_cast<int>(rows.size()); ++r) {
            for (int c = 0; c < 3; ++c) {
                auto* cell = new QLabel(rows[static_cast<std::size_t>(r)][c], this);
                // Greyed: its interval is wider than the figure (the text says so too).
                if (unreliable[static_cast<std::size_t>(r)])
                    cell->setStyleSheet(QStringLiteral("color: #8a8a8a;"));
                cell->setWordWrap(c > 0);
                grid->addWidget(cell, r + 1, c);
            }
        }
        fit_lines_[ju]->setText(with_range(ImpedanceText::fitLine(joint)));
    }
    show();
}

QString ImpedanceResultCard::jointText(int joint) const {
    const auto ju = static_cast<std::size_t>(joint);
    QStringList parts{joint_titles_[ju]->text()};
    QGridLayout* grid = tables_[ju];
    for (int i = 0; i < grid->count(); ++i) {
        if (auto* l = qobject_cast<QLabel*>(grid->itemAt(i)->widget())) parts << l->text();
    }
    parts << fit_lines_[ju]->text();
    return parts.join(QLatin1Char('\n'));
}

}  // namespace exo::ui
