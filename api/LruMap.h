#pragma once
// A map that keeps its entries most recently used first, and drops the least
// recently used once their costs together would pass a limit: the one
// eviction rule of the service's caches (the encoded images, the uploaded
// meshes, the planner's mesh facts, the file meshes' digests). A cost is
// what the cache counts: bytes, or 1 an entry where it bounds how many.
//
// Not thread-safe: each cache holds its own lock around it, and keeps its own
// counters of hits and misses (what a hit is differs from cache to cache).
// Pointers to values stay valid until their entry leaves.
#include <cstddef>
#include <list>
#include <unordered_map>
#include <utility>

namespace phongd {

template <typename Key, typename Value>
class LruMap {
public:
    explicit LruMap(std::size_t limit) : m_limit(limit) {}

    // The value held under key, made the most recently used; nullptr where none.
    Value* find(const Key& key) {
        const auto found = m_byKey.find(key);
        if (found == m_byKey.end()) return nullptr;
        m_order.splice(m_order.begin(), m_order, found->second);
        return &found->second->value;
    }

    // The value held under key, left where it is in the order; nullptr where none.
    const Value* peek(const Key& key) const {
        const auto found = m_byKey.find(key);
        return found == m_byKey.end() ? nullptr : &found->second->value;
    }

    struct Inserted {
        Value* value = nullptr;   // the one held now under key; nullptr: not kept
        bool added = false;       // false: key was held already (that value stays) or cost alone passes the limit
        std::size_t evicted = 0;  // entries dropped to make room
    };

    // Keeps value under key, as the most recently used, unless key is held
    // already (the held value stays, made the most recent: two threads that
    // made the same value at once keep the first) or its cost alone passes
    // the limit (nothing changes). The least recently used leave first until
    // the costs fit.
    Inserted insert(const Key& key, Value value, std::size_t cost = 1) {
        if (Value* held = find(key)) return {held, false, 0};
        if (cost > m_limit) return {};
        Inserted inserted;
        while (m_cost + cost > m_limit && !m_order.empty()) {
            m_cost -= m_order.back().cost;
            m_byKey.erase(m_order.back().key);
            m_order.pop_back();
            ++inserted.evicted;
        }
        m_order.push_front(Entry{key, std::move(value), cost});
        m_byKey.emplace(key, m_order.begin());
        m_cost += cost;
        inserted.value = &m_order.front().value;
        inserted.added = true;
        return inserted;
    }

    // Drops key's entry; false where none.
    bool erase(const Key& key) {
        const auto found = m_byKey.find(key);
        if (found == m_byKey.end()) return false;
        m_cost -= found->second->cost;
        m_order.erase(found->second);
        m_byKey.erase(found);
        return true;
    }

    std::size_t size() const { return m_order.size(); }
    std::size_t cost() const { return m_cost; }
    std::size_t limit() const { return m_limit; }

private:
    struct Entry {
        Key key;
        Value value;
        std::size_t cost;
    };

    const std::size_t m_limit;
    std::list<Entry> m_order;  // most recently used first
    std::unordered_map<Key, typename std::list<Entry>::iterator> m_byKey;
    std::size_t m_cost = 0;
};

}  // namespace phongd
