#pragma once
// Everything `phongd serve` can be told, with its defaults. Each field has a
// flag and a PHONGD_* environment variable (server/main.cpp).
#include "Limits.h"
#include "context/GLContext.h"

#include <cstddef>
#include <string>

namespace phongd {

struct ServiceConfig {
    std::string host = "127.0.0.1";
    int port = 8080;
    ContextOptions context;
    int workers = 0;         // render workers, one GL context each; 0: one per CPU
    int queueCapacity = 16;  // scenes waiting for a worker; beyond it, 503
    Limits limits;
    std::size_t maxBodyBytes = 16 * 1024 * 1024;
    int readTimeoutSeconds = 10;
    int writeTimeoutSeconds = 10;
    int keepAliveTimeoutSeconds = 5;
    int keepAliveMaxRequests = 1000;
    int renderDeadlineMs = 10'000;  // from arrival to encoded image; 504 past it
    int httpThreads = 16;
};

}  // namespace phongd
