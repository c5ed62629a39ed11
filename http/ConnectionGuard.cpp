#include "ConnectionGuard.h"

#include <sys/socket.h>

namespace phongd {

void ConnectionGuard::shutDown(Entry& entry) {
    entry.closedByGuard = true;
    // Wakes the owner wherever it waits on the socket; it closes the descriptor.
    ::shutdown(entry.fd, SHUT_RDWR);
}

bool ConnectionGuard::admit(int fd, const std::string& peer, Id& id) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_draining) return false;
    // Connections already shut down by the guard count no more: their owners
    // are on their way out.
    int live = 0, livePeer = 0;
    Entry* oldest = nullptr;
    Entry* oldestOfPeer = nullptr;
    for (Entry& entry : m_entries) {
        if (entry.closedByGuard) continue;
        ++live;
        const bool samePeer = entry.peer == peer;
        if (samePeer) ++livePeer;
        if (!entry.idle) continue;
        if (!oldest || entry.idleSince < oldest->idleSince) oldest = &entry;
        if (samePeer && (!oldestOfPeer || entry.idleSince < oldestOfPeer->idleSince)) oldestOfPeer = &entry;
    }
    if (m_maxPerClient > 0 && livePeer >= m_maxPerClient) {
        // The peer makes room among its own connections, never another's.
        if (!oldestOfPeer) {
            ++m_refused;
            return false;
        }
        shutDown(*oldestOfPeer);
        ++m_reaped;
    } else if (live >= m_max) {
        if (!oldest) {
            ++m_refused;
            return false;
        }
        // The reaped connection leaves the count when its owner releases it, a
        // moment later: the newcomer does not wait for that.
        shutDown(*oldest);
        ++m_reaped;
    }
    id = m_entries.insert(m_entries.end(), Entry{fd, peer, true, false, Clock::now()});
    return true;
}

bool ConnectionGuard::setBusy(Id id) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (id->closedByGuard) return false;
    id->idle = false;
    return true;
}

void ConnectionGuard::setIdle(Id id) {
    std::lock_guard<std::mutex> lock(m_mutex);
    id->idle = true;
    id->idleSince = Clock::now();
    if (m_draining && !id->closedByGuard) shutDown(*id);
}

void ConnectionGuard::release(Id id) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_entries.erase(id);
    }
    m_changed.notify_all();
}

void ConnectionGuard::beginDrain() {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_draining = true;
    for (Entry& entry : m_entries) {
        if (entry.idle && !entry.closedByGuard) shutDown(entry);
    }
}

bool ConnectionGuard::draining() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_draining;
}

void ConnectionGuard::closeAll() {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_draining = true;
    for (Entry& entry : m_entries) {
        if (!entry.closedByGuard) shutDown(entry);
    }
}

bool ConnectionGuard::waitUntilNone(Clock::time_point until) {
    std::unique_lock<std::mutex> lock(m_mutex);
    return m_changed.wait_until(lock, until, [this] { return m_entries.empty(); });
}

bool ConnectionGuard::waitUntilNone() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_changed.wait(lock, [this] { return m_entries.empty(); });
    return true;
}

int ConnectionGuard::open() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return static_cast<int>(m_entries.size());
}

int ConnectionGuard::refused() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_refused;
}

int ConnectionGuard::reaped() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_reaped;
}

}  // namespace phongd
