#pragma once
// The HTTP face of phongd (DESIGN.md §4): routes, request checks, problem
// answers, request logs. Thin: it parses, hands the scene to the RenderQueue,
// encodes what comes back, and never touches GL. Handlers do not throw.
#include "RenderQueue.h"
#include "ServiceConfig.h"

#include <memory>

namespace phongd {

class HttpService {
public:
    HttpService(const ServiceConfig& config, RenderQueue& queue);
    ~HttpService();
    HttpService(const HttpService&) = delete;
    HttpService& operator=(const HttpService&) = delete;

    // Binds host:port (port 0: any free one); returns the bound port, or -1.
    int bind();
    // Serves until stop(); returns false when the listener failed.
    bool run();
    // Any thread: stops accepting, lets requests in flight finish.
    void stop();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace phongd
