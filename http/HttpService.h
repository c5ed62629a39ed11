#pragma once
// The HTTP face of phongd (docs/design.md §4): routes, request checks, problem
// answers, request logs; the connection model is in docs/operations.md. Thin: it parses, hands the scene to the RenderQueue,
// encodes what comes back, and never touches GL. Handlers do not throw.
// Its parts, one file each beside this one: the routes (Routes.h), the
// checks made before a route runs (RequestChecks.h), the request log
// (RequestLog.cpp), the connection layer (HttpConnections.cpp, over
// ServerCore.h), and the handlers (RenderHandlers.cpp, ServiceHandlers.cpp);
// HttpServiceImpl.h holds the state they share.
#include "RenderQueue.h"
#include "ServiceConfig.h"

#include <chrono>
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
    // Any thread: /v1/ready answers 503 from now on; everything else is served as before.
    void markStopping();
    // Any thread: stops accepting (run() returns); connections stay open.
    // /v1/ready answers 503 from now on too.
    void stop();
    // After run() returns: closes idle connections, lets requests in flight
    // finish (answered with Connection: close) for up to drainTime, then
    // cancels what is left. True when everything finished in time.
    bool drain(std::chrono::milliseconds drainTime);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace phongd
