#include "MeshDigestMemo.h"

#include "LruMap.h"

#include <mutex>

namespace phongd {

namespace {

class Memo {
public:
    std::optional<std::string> find(const std::string& key) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        const std::string* digest = m_digests.find(key);
        return digest ? std::optional<std::string>(*digest) : std::nullopt;
    }

    // Two requests that read the same file at once make the same digest: the first is kept.
    void insert(const std::string& key, const std::string& digest) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_digests.insert(key, digest);
    }

private:
    std::mutex m_mutex;
    LruMap<std::string, std::string> m_digests{kMeshDigestMemoEntries};  // a cost of 1 an entry
};

Memo& memo() {
    static Memo instance;
    return instance;
}

}  // namespace

std::optional<std::string> rememberedMeshDigest(const std::string& key) { return memo().find(key); }

void rememberMeshDigest(const std::string& key, const std::string& contentDigest) { memo().insert(key, contentDigest); }

}  // namespace phongd
