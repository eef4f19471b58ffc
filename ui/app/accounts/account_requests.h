#pragma once
// The account service's calls the window makes, run on the database worker (a login checks
// an Argon2id hash: a noticeable time, never on the GUI thread). Each one that records an
// audit row announces it (DatabaseWorker::auditChanged).
#include <functional>

#include <QString>

#include "services/accounts/account_service.h"
#include "ui/app/common/app_context.h"
#include "ui/app/common/database_worker.h"

class QObject;

namespace exo::ui {

// The service over the worker's connection, with the context's password cost.
accounts::AccountService accountService(db::Connection& c, accounts::PasswordCost cost);

void requestLogin(AppContext& context, QObject* receiver, const QString& user_name,
                  const QString& password,
                  std::function<void(DbResult<accounts::LoginResult>)> done);
// Recorded and forgotten: a failure is reported through DatabaseWorker::writeFailed.
void requestLogout(AppContext& context, const accounts::Actor& actor);
void requestLockRecord(AppContext& context, const accounts::Actor& actor);

}  // namespace exo::ui
