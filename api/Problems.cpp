#include "Problems.h"

namespace phongd {

void Problems::add(std::string pointer, std::string detail) {
    if (m_list.size() >= m_cap) {
        m_truncated = true;
        return;
    }
    m_list.push_back({std::move(pointer), std::move(detail)});
}

std::string escapePointerToken(const std::string& token) {
    std::string escaped;
    escaped.reserve(token.size());
    for (char c : token) {
        if (c == '~') escaped += "~0";
        else if (c == '/') escaped += "~1";
        else escaped += c;
    }
    return escaped;
}

}  // namespace phongd
