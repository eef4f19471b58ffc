#pragma once
// A station's ear on the server: its own libpq connection, LISTENing on kChangeChannel
// (db/migration_change_notices.h), driven by the caller's event loop without ever waiting:
// it exposes its socket, the caller waits for it to be ready (a QSocketNotifier, poll())
// and calls advance(), which moves the connection on and returns the notices that have
// arrived. A connection that fails or is lost stays Lost: open a new listener to retry.
// Qt-free; its libpq calls are in pg_change_listener.cpp.
#include <memory>
#include <string>
#include <vector>

#include "db/change_notice.h"

namespace exo::db {

class ChangeListener {
  public:
    // Starts connecting to the server at `uri` and returns at once (libpq's
    // PQconnectStartParams; only a host name's lookup may wait). Throws DbError for a
    // malformed URI or one with a password; a server that cannot be reached makes it Lost.
    explicit ChangeListener(const std::string& uri);
    ~ChangeListener();
    ChangeListener(const ChangeListener&) = delete;
    ChangeListener& operator=(const ChangeListener&) = delete;

    // Connecting until the server has confirmed the LISTEN: changes committed from then on
    // are heard, so a station re-reads what it shows once it is Listening.
    enum class State { Connecting, Listening, Lost };
    State state() const;
    // The socket to wait on; -1 when Lost. It may change while Connecting: read it again
    // after each advance().
    int socket() const;
    // Whether advance() waits for the socket to be writable (while Connecting), else readable.
    bool wantsWrite() const;
    // Does what can be done now without waiting (call it when the socket is ready): moves
    // the connection on, reads what arrived. The notices that arrived, in commit order;
    // payloads that are not notices are dropped.
    std::vector<ChangeNotice> advance();
    // Why it is Lost (libpq's words); empty otherwise.
    const std::string& error() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace exo::db
