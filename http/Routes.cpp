#include "Routes.h"

#include "Playground.h"

#include <httplib.h>

namespace phongd {

namespace {

const char* methodName(Method method) {
    switch (method) {
    case Method::Get: return "GET";
    case Method::Post: return "POST";
    case Method::Put: return "PUT";
    }
    return "?";
}

// parameter: the regular expression of the path's one parameter ("{file}")
// where it ends in one.
Route route(std::string path, std::vector<Endpoint> endpoints, const char* parameter = nullptr) {
    Route r;
    r.path = std::move(path);
    r.prefix = parameter != nullptr;
    r.match = r.prefix ? r.path.substr(0, r.path.find('{')) : r.path;
    r.pattern = r.prefix ? r.match + parameter : r.path;
    r.endpoints = std::move(endpoints);
    for (const Endpoint& endpoint : r.endpoints) {
        r.allow += methodName(endpoint.method) + std::string(", ");
        if (endpoint.method == Method::Get) r.allow += "HEAD, ";
    }
    r.allow += "OPTIONS";
    return r;
}

}  // namespace

bool Route::allows(const std::string& method) const {
    for (std::size_t at = 0; at < allow.size();) {
        const std::size_t end = std::min(allow.find(", ", at), allow.size());
        if (allow.compare(at, end - at, method) == 0) return true;
        at = end + 2;
    }
    return false;
}

const std::vector<Route>& routeTable() {
    using H = RouteHandlers;
    static const std::vector<Route> routes{
        route("/v1/render", {{Method::Post, &H::render}}),
        route("/v1/compare", {{Method::Post, &H::compare}}),
        route("/v1/meshes", {{Method::Put, &H::uploadMesh}}),
        route("/v1/health", {{Method::Get, &H::health}}),
        route("/v1/ready", {{Method::Get, &H::ready}}),
        route("/v1/info", {{Method::Get, &H::info}}),
        route("/v1/openapi.json", {{Method::Get, &H::openApi}}),
        route("/v1/scene.schema.json", {{Method::Get, &H::sceneSchema}}),
        route("/metrics", {{Method::Get, &H::scrapeMetrics}}),
        // The playground's page and files (Playground.h); a file's name is
        // plain, so no path under /assets/ can climb out of it.
        route(kPlaygroundRoutes[0], {{Method::Get, &H::playground}}),
        route(kPlaygroundRoutes[1], {{Method::Get, &H::playground}}, "[A-Za-z0-9._-]+"),
        route(kPlaygroundRoutes[2], {{Method::Get, &H::playground}}),
    };
    return routes;
}

const Route* routeFor(const std::string& path) {
    for (const Route& route : routeTable()) {
        if (route.prefix ? path.rfind(route.match, 0) == 0 : path == route.match) return &route;
    }
    return nullptr;
}

void installRoutes(httplib::Server& server, RouteHandlers& handlers) {
    for (const Route& route : routeTable()) {
        for (const Endpoint& endpoint : route.endpoints) {
            const RouteHandler handle = endpoint.handle;
            auto handler = [&handlers, handle](const httplib::Request& req, httplib::Response& res) {
                (handlers.*handle)(req, res);
            };
            switch (endpoint.method) {
            case Method::Get: server.Get(route.pattern, handler); break;
            case Method::Post: server.Post(route.pattern, handler); break;
            case Method::Put: server.Put(route.pattern, handler); break;
            }
        }
    }
}

}  // namespace phongd
