#include "ui/app/window/pending_rescue_import.h"

#include <QStatusBar>

#include "services/accounts/actor.h"
#include "services/records/pending_rescues.h"
#include "ui/app/accounts/current_user.h"
#include "ui/app/common/app_context.h"
#include "ui/app/common/database_worker.h"
#include "ui/app/common/server_changes.h"

namespace exo::ui {

PendingRescueImport::PendingRescueImport(AppContext& context, const ServerChanges& server,
                                         QStatusBar& bar, QObject* parent)
    : QObject(parent), context_(context), bar_(bar) {
    connect(&server, &ServerChanges::listeningChanged, this, [this](bool listening) {
        if (listening) importNow();
    });
    connect(&context_.user, &CurrentUser::changed, this, &PendingRescueImport::importNow);
}

void PendingRescueImport::importNow() {
    if (running_ || !context_.user.signedIn()) return;
    running_ = true;
    const db::AuditUser who = accounts::auditUser(context_.user.actor());
    const auto limits = context_.device_limits;
    using Imports = std::vector<records::PendingImport>;
    context_.worker.request<Imports>(
        this,
        [who, limits](db::Connection& c) { return records::importPendingRescues(c, who, limits); },
        [this](DbResult<Imports> r) {
            running_ = false;
            if (!r.ok()) return;  // the server went again: the next time it is heard
            int imported = 0;
            QString problem;
            for (const records::PendingImport& p : *r.value) {
                if (p.imported) {
                    ++imported;
                    context_.worker.announce(DatabaseWorker::Change::Sessions, 0);
                }
                if (!p.error.empty() && problem.isEmpty())
                    problem = QString::fromStdString(p.error);
            }
            if (!problem.isEmpty()) {
                bar_.showMessage(tr("A session kept on this station could not go into the clinic "
                                    "server: %1")
                                     .arg(problem));
            } else if (imported > 0) {
                bar_.showMessage(tr("%n session(s) kept on this station while the clinic server "
                                    "was away went into it.",
                                    nullptr, imported),
                                 30000);
            }
        });
}

}  // namespace exo::ui
