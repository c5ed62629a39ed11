#pragma once
// The open client connections: how many there may be, which of them are idle,
// and closing them from outside their own thread (to make room, or to drain).
//
// Connection model (docs/operations.md): every admitted connection has a
// thread of its own for its whole life, so a slow or idle client holds a
// thread and a socket, never another client's turn; the number of connections
// is the bound. Past it, the oldest idle connection (no request in progress:
// between keep-alive requests, or not a byte sent yet) is closed to make room;
// with none idle, the newcomer is answered 503 at once by the accepting thread.
// One client address may hold at most its own bound of them: past it, that
// address's own oldest idle connection is closed, or its newcomer refused, so
// one address can't take every slot from the others.
//
// Thread: all of it may be called from any thread. A socket is shut down from
// outside only under the registry's lock, and its owner unregisters it under
// that lock before closing it, so a shutdown never reaches a reused descriptor.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <list>
#include <mutex>
#include <string>

namespace phongd {

class ConnectionGuard {
public:
    using Clock = std::chrono::steady_clock;
    struct Entry {
        int fd = -1;
        std::string peer;  // the client's address
        bool idle = true;
        bool closedByGuard = false;  // shut down from outside: to make room, or draining
        Clock::time_point idleSince;
    };
    using Id = std::list<Entry>::iterator;

    // maxPerClient: connections one peer address may hold; 0: no bound of its own.
    explicit ConnectionGuard(int maxConnections, int maxPerClient = 0)
        : m_max(maxConnections), m_maxPerClient(maxPerClient) {}

    // Registers fd, from the client address peer, as a new, idle connection.
    // Past the peer's bound, closes the peer's oldest idle one to make room;
    // past the whole bound, the oldest idle one. False when there is none to
    // close (the caller answers 503) or the service is draining.
    bool admit(int fd, const std::string& peer, Id& id);
    // The owner's thread: a request begins (false: the guard closed the
    // connection meanwhile, so the owner stops) or ends.
    bool setBusy(Id id);
    void setIdle(Id id);
    // The owner's thread, before it closes fd.
    void release(Id id);

    // Stop admitting; close every idle connection now, and each busy one as it
    // turns idle (its owner sees draining() and answers Connection: close).
    void beginDrain();
    bool draining() const;
    // Shuts down every connection, busy or not (the end of a drain).
    void closeAll();
    // Blocks until no connection is open or until the time; true when none is.
    bool waitUntilNone(Clock::time_point until);
    bool waitUntilNone();

    int open() const;
    int refused() const;  // answered 503 for want of room, since start
    int reaped() const;   // idle ones closed to make room, since start
    int limit() const { return m_max; }

private:
    void shutDown(Entry& entry);  // m_mutex held

    const int m_max;
    const int m_maxPerClient;
    mutable std::mutex m_mutex;
    std::condition_variable m_changed;
    std::list<Entry> m_entries;  // in order of admission
    bool m_draining = false;
    int m_refused = 0;
    int m_reaped = 0;
};

}  // namespace phongd
