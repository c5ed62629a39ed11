#include "MeshDigestMemo.h"

#include <list>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace phongd {

namespace {

class Memo {
public:
    std::optional<std::string> find(const std::string& key) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        const auto found = m_byKey.find(key);
        if (found == m_byKey.end()) return std::nullopt;
        m_order.splice(m_order.begin(), m_order, found->second);
        return found->second->second;
    }

    void insert(const std::string& key, const std::string& digest) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        if (m_byKey.count(key)) return;  // two requests read it at once: the same digest
        m_order.emplace_front(key, digest);
        m_byKey.emplace(key, m_order.begin());
        if (m_order.size() > kMeshDigestMemoEntries) {
            m_byKey.erase(m_order.back().first);
            m_order.pop_back();
        }
    }

private:
    std::mutex m_mutex;
    std::list<std::pair<std::string, std::string>> m_order;  // most recently used first
    std::unordered_map<std::string, std::list<std::pair<std::string, std::string>>::iterator> m_byKey;
};

Memo& memo() {
    static Memo instance;
    return instance;
}

}  // namespace

std::optional<std::string> rememberedMeshDigest(const std::string& key) { return memo().find(key); }

void rememberMeshDigest(const std::string& key, const std::string& contentDigest) { memo().insert(key, contentDigest); }

}  // namespace phongd
