#pragma once
// Everything `phongd serve` can be told, with its defaults. Each field has a
// flag and a PHONGD_* environment variable (cli/main.cpp).
#include "Limits.h"
#include "context/GLContext.h"

#include <cstddef>
#include <string>
#include <vector>

namespace phongd {

struct ServiceConfig {
    std::string host = "127.0.0.1";
    int port = 8080;
    ContextOptions context;
    int workers = 0;         // render workers, one GL context each; 0: one per CPU
    int referenceThreads = 0;  // the reference pool's CPU threads, one job each; 0: one per CPU
    int queueCapacity = 16;  // scenes waiting for a worker; beyond it, 503
    Limits limits;
    // Large enough for a mesh at the default vertex limit as JSON numbers: a
    // million vertices with normals and two million triangles is 105 MB
    // (README.md, "The service"). The bodies in flight stay bounded below.
    std::size_t maxBodyBytes = 128 * 1024 * 1024;
    // Request bodies being read or held at once, by their Content-Length; past it, 503.
    std::size_t maxBodyBytesInFlight = 256 * 1024 * 1024;
    int readTimeoutSeconds = 10;
    int writeTimeoutSeconds = 10;
    int keepAliveTimeoutSeconds = 5;
    int keepAliveMaxRequests = 1000;
    int renderDeadlineMs = 10'000;  // from arrival to encoded image; 504 past it
    int maxConnections = 2048;     // open client connections; past it an idle one is closed, or 503
    // Open connections from one client address, so that one address can't
    // take every slot; past it that address's own oldest idle one is closed,
    // or 503. 0: no bound of its own (behind a proxy, where every connection
    // comes from the proxy's address and the proxy bounds its clients).
    int maxConnectionsPerClient = 256;
    int requestTimeoutMs = 10'000;  // a whole request, head and body, from its first byte; 408 past it
    int drainMs = 10'000;           // after SIGTERM: how long requests in flight may take to finish
    // After SIGTERM and before the listener closes: how long /v1/ready answers
    // 503 while the service goes on accepting, for balancers that learn of a
    // stop only from the probe (a Kubernetes Service's endpoints).
    int unreadyMs = 0;
    std::size_t cacheBytes = 64 * 1024 * 1024;  // encoded images kept by scene digest; 0: no cache
    std::size_t meshStoreBytes = 256 * 1024 * 1024;  // meshes uploaded by PUT /v1/meshes; 0: none kept
    std::vector<std::string> corsOrigins;       // origins whose pages may call the service; empty: none
    std::string logLevel = "info";              // the least level logged: info, warning or error
};

}  // namespace phongd
