// The route table (http/Routes.h) against api/openapi.json: every route in
// the table is a path of the document answering the same methods, and every
// path of the document is a route; and the Allow each route gives.
#include "Routes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#ifndef PHONGD_OPENAPI_DOCUMENT
#error "PHONGD_OPENAPI_DOCUMENT must name api/openapi.json"
#endif

namespace phongd {
namespace {

nlohmann::json openApiPaths() {
    std::ifstream in(PHONGD_OPENAPI_DOCUMENT);
    return nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()))
        .at("paths");
}

// "GET, HEAD, OPTIONS" → {"get", "head", "options"}, as OpenAPI names operations.
std::set<std::string> operationsOf(const std::string& allow) {
    std::set<std::string> operations;
    for (std::size_t at = 0; at < allow.size();) {
        const std::size_t end = std::min(allow.find(", ", at), allow.size());
        std::string method = allow.substr(at, end - at);
        std::transform(method.begin(), method.end(), method.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        operations.insert(method);
        at = end + 2;
    }
    return operations;
}

const std::set<std::string> kOperations{"get", "put", "post", "delete", "options", "head", "patch", "trace"};

TEST(RouteTableTest, EveryRouteIsInTheDocumentWithItsMethods) {
    const nlohmann::json paths = openApiPaths();
    for (const Route& route : routeTable()) {
        ASSERT_TRUE(paths.contains(route.path)) << route.path << " is not a path of api/openapi.json";
        std::set<std::string> documented;
        for (const auto& [key, value] : paths.at(route.path).items()) {
            if (kOperations.count(key)) documented.insert(key);
        }
        EXPECT_EQ(operationsOf(route.allow), documented) << route.path << " answers " << route.allow;
        for (const Endpoint& endpoint : route.endpoints) EXPECT_NE(endpoint.handle, nullptr) << route.path;
    }
}

TEST(RouteTableTest, EveryPathOfTheDocumentIsARoute) {
    std::set<std::string> routes;
    for (const Route& route : routeTable()) EXPECT_TRUE(routes.insert(route.path).second) << "two rows for " << route.path;
    const nlohmann::json paths = openApiPaths();
    for (const auto& [path, operations] : paths.items()) {
        EXPECT_TRUE(routes.count(path)) << path << " is in api/openapi.json but no route serves it";
    }
}

TEST(RouteTableTest, ARequestPathFindsItsRoute) {
    ASSERT_NE(routeFor("/v1/render"), nullptr);
    EXPECT_EQ(routeFor("/v1/render")->allow, "POST, OPTIONS");
    EXPECT_TRUE(routeFor("/v1/render")->allows("POST"));
    EXPECT_FALSE(routeFor("/v1/render")->allows("GET"));
    EXPECT_FALSE(routeFor("/v1/render")->allows("POS"));
    ASSERT_NE(routeFor("/v1/meshes"), nullptr);
    EXPECT_EQ(routeFor("/v1/meshes")->allow, "PUT, OPTIONS");
    ASSERT_NE(routeFor("/v1/health"), nullptr);
    EXPECT_EQ(routeFor("/v1/health")->allow, "GET, HEAD, OPTIONS");
    EXPECT_TRUE(routeFor("/v1/health")->allows("HEAD"));
    // A path with a parameter takes every name after its prefix.
    const Route* asset = routeFor("/assets/playground.js");
    ASSERT_NE(asset, nullptr);
    EXPECT_EQ(asset->path, "/assets/{file}");
    EXPECT_EQ(asset->match, "/assets/");
    EXPECT_EQ(asset->pattern, "/assets/[A-Za-z0-9._-]+");
    EXPECT_EQ(routeFor("/v1/render/x"), nullptr);
    EXPECT_EQ(routeFor("/v1/nothing"), nullptr);
}

}  // namespace
}  // namespace phongd
