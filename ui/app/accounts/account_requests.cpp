#include "ui/app/accounts/account_requests.h"

#include <QCoreApplication>
#include <QObject>

namespace exo::ui {
namespace {

// A recording nobody waits on: its failure still reaches the status bar.
void record(AppContext& context, const QString& what,
            std::function<void(accounts::AccountService&)> call) {
    const accounts::PasswordCost cost = context.password_cost;
    DatabaseWorker* worker = &context.worker;
    worker->request<Done>(
        worker,
        [call = std::move(call), cost](db::Connection& c) {
            accounts::AccountService s = accountService(c, cost);
            call(s);
            return Done{};
        },
        [worker, what](DbResult<Done> r) {
            if (!r.ok()) worker->reportFailure(what, r.error);
            worker->announce(DatabaseWorker::Change::Audit, 0);
        });
}

}  // namespace

accounts::AccountService accountService(db::Connection& c, accounts::PasswordCost cost) {
    return accounts::AccountService(
        c, [] { return std::chrono::system_clock::now(); }, cost);
}

void requestLogin(AppContext& context, QObject* receiver, const QString& user_name,
                  const QString& password,
                  std::function<void(DbResult<accounts::LoginResult>)> done) {
    const accounts::PasswordCost cost = context.password_cost;
    DatabaseWorker* worker = &context.worker;
    context.worker.request<accounts::LoginResult>(
        receiver,
        [name = user_name.toStdString(), password = password.toStdString(),
         cost](db::Connection& c) { return accountService(c, cost).login(name, password, "gui"); },
        [worker, done = std::move(done)](DbResult<accounts::LoginResult> r) {
            worker->announce(DatabaseWorker::Change::Audit, 0);  // success or failure
            done(std::move(r));
        });
}

void requestLogout(AppContext& context, const accounts::Actor& actor) {
    record(context, QCoreApplication::translate("exo::ui::AccountText", "record the log-out"),
           [actor](accounts::AccountService& s) { s.logout(actor); });
}

void requestLockRecord(AppContext& context, const accounts::Actor& actor) {
    record(context, QCoreApplication::translate("exo::ui::AccountText", "record the lock"),
           [actor](accounts::AccountService& s) { s.recordLock(actor); });
}

}  // namespace exo::ui
