#include "Cors.h"

#include <httplib.h>

#include <algorithm>

namespace phongd {

bool CorsPolicy::allows(const httplib::Request& req) const {
    if (!req.has_header("Origin")) return false;
    const std::string origin = req.get_header_value("Origin");
    return std::any_of(m_origins.begin(), m_origins.end(),
                       [&](const std::string& allowed) { return allowed == "*" || allowed == origin; });
}

void CorsPolicy::decorate(const httplib::Request& req, httplib::Response& res) const {
    if (!enabled()) return;
    // The answer differs by Origin whenever CORS is on: caches must keep them apart.
    res.set_header("Vary", "Origin");
    if (!allows(req)) return;
    res.set_header("Access-Control-Allow-Origin", req.get_header_value("Origin"));
    // What a page may read beyond the CORS-safelisted headers; Timing-Allow-Origin
    // lets it see Server-Timing through the Resource Timing API too.
    res.set_header("Access-Control-Expose-Headers",
                   "ETag, Server-Timing, Phongd-Plan, Phongd-Warning, X-Request-Id, Retry-After");
    res.set_header("Timing-Allow-Origin", req.get_header_value("Origin"));
}

void CorsPolicy::preflight(const httplib::Request& req, httplib::Response& res, const std::string& methods) const {
    if (!allows(req)) return;  // decorate() has been called for every request
    res.set_header("Access-Control-Allow-Methods", methods);
    res.set_header("Access-Control-Allow-Headers", "Content-Type, If-None-Match, X-Request-Id");
    res.set_header("Access-Control-Max-Age", "600");
}

}  // namespace phongd
