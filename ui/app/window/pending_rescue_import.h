#pragma once
// The sessions this station kept while its clinic server was away (services/records/
// pending_rescues.h), imported by themselves on the worker's thread each time the server is
// heard again and each time someone logs in, as whoever is logged in; the window's status bar
// says how many went in, or why one did not. A session's own end imports its rescue too
// (runRecordedSessionAndEstimate): whichever comes first takes it.
#include <QObject>

class QStatusBar;

namespace exo::ui {

struct AppContext;
class ServerChanges;

class PendingRescueImport : public QObject {
    Q_OBJECT
  public:
    PendingRescueImport(AppContext& context, const ServerChanges& server, QStatusBar& bar,
                        QObject* parent = nullptr);

  private:
    void importNow();

    AppContext& context_;
    QStatusBar& bar_;
    bool running_ = false;
};

}  // namespace exo::ui
