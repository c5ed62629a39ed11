#pragma once
// Cross-origin requests (the Fetch standard's CORS protocol): off unless
// origins are configured, so that no page on another origin can read
// phongd's answers by default.
#include <string>
#include <vector>

namespace httplib {
struct Request;
struct Response;
}  // namespace httplib

namespace phongd {

class CorsPolicy {
public:
    // origins: exact origins ("https://example.com"), or "*" for any; empty: off.
    explicit CorsPolicy(std::vector<std::string> origins) : m_origins(std::move(origins)) {}

    bool enabled() const { return !m_origins.empty(); }
    // Whether the request comes from an origin that may read the answer.
    bool allows(const httplib::Request& req) const;
    // The headers an allowed cross-origin answer carries; nothing otherwise.
    void decorate(const httplib::Request& req, httplib::Response& res) const;
    // The rest of a preflight's answer (OPTIONS with Access-Control-Request-Method),
    // after decorate(), for a route that allows `methods` ("POST, OPTIONS").
    void preflight(const httplib::Request& req, httplib::Response& res, const std::string& methods) const;

private:
    std::vector<std::string> m_origins;
};

}  // namespace phongd
