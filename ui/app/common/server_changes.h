#pragma once
// The other stations' changes, heard from the server (issue 28, item 4): a
// db::ChangeListener driven on the GUI thread by a QSocketNotifier (libpq's asynchronous
// calls never wait, so no thread polls), its notices announced through the worker's typed
// change signals, so every page that refreshes on them refreshes on another station's
// changes. This station's own come back too: one more read, never a loop (a read announces
// nothing). A lost connection is retried after 1 s, 2 s, 4 s... at most 30 s apart; each
// time it listens again (the first time too) every change is announced once, so each page
// re-reads what it shows: what changed while nobody listened was not heard.
#include <memory>
#include <string>

#include <QObject>
#include <QTimer>

class QSocketNotifier;

namespace exo::db {
class ChangeListener;
}

namespace exo::ui {

class DatabaseWorker;

class ServerChanges : public QObject {
    Q_OBJECT
  public:
    // Starts listening to the server at `uri` (a postgresql:// URI) at once.
    ServerChanges(std::string uri, DatabaseWorker& worker, QObject* parent = nullptr);
    ~ServerChanges() override;

    bool listening() const { return listening_; }
    // The wait before the next try while not listening, ms (0: none pending).
    int retryDelayMs() const { return retry_.isActive() ? retry_.interval() : 0; }

  signals:
    // Listening (the pages have just been told to re-read), or the connection was lost.
    void listeningChanged(bool listening);

  private:
    void open();
    void onReady();
    void watchSocket();
    void lose();

    std::string uri_;
    DatabaseWorker& worker_;
    std::unique_ptr<db::ChangeListener> listener_;
    std::unique_ptr<QSocketNotifier> notifier_;
    QTimer retry_;             // the next try after a loss
    QTimer connect_deadline_;  // libpq's asynchronous connect has no timeout of its own
    int backoff_ms_ = 1000;
    bool listening_ = false;
};

}  // namespace exo::ui
