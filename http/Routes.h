#pragma once
// Every route of the service, once: its path as api/openapi.json names it, the
// methods it answers and the handler of each. HttpService registers the
// handlers with httplib from this table (installRoutes), and answers 405 and
// OPTIONS with the Allow it gives; RouteTableTest holds it to the document.
#include <string>
#include <vector>

namespace httplib {
struct Request;
struct Response;
class Server;
}  // namespace httplib

namespace phongd {

// The handlers of the routes below (HttpService's). Each runs on its
// connection's thread and answers every failure itself: none throws.
class RouteHandlers {
public:
    virtual void render(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void compare(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void uploadMesh(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void health(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void ready(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void info(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void openApi(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void sceneSchema(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void scrapeMetrics(const httplib::Request& req, httplib::Response& res) = 0;
    virtual void playground(const httplib::Request& req, httplib::Response& res) = 0;

protected:
    ~RouteHandlers() = default;
};

using RouteHandler = void (RouteHandlers::*)(const httplib::Request&, httplib::Response&);

// HEAD is answered wherever GET is (httplib runs the GET handler and sends no
// body), and OPTIONS everywhere (HttpService answers it before routing).
enum class Method { Get, Post, Put };

struct Endpoint {
    Method method;
    RouteHandler handle;
};

struct Route {
    std::string path;     // as api/openapi.json names it: "/v1/render", "/assets/{file}"
    // What requests it takes: the path itself, or where the path ends in a
    // parameter, every path that begins with what comes before it ("/assets/").
    std::string match;
    bool prefix = false;
    std::string pattern;  // httplib's pattern: match, and the parameter's regular expression
    std::vector<Endpoint> endpoints;
    std::string allow;    // its Allow header: "GET, HEAD, OPTIONS"

    bool allows(const std::string& method) const;
};

// Every route, in the order of api/openapi.json's paths.
const std::vector<Route>& routeTable();

// The route a request path is for; nullptr: none (a 404).
const Route* routeFor(const std::string& path);

// Registers each endpoint's handler with the server (for GET, HEAD too).
void installRoutes(httplib::Server& server, RouteHandlers& handlers);

}  // namespace phongd
