#include "ServerCore.h"

#include "MultipartBody.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

namespace phongd {

bool ServerCore::processRequest(httplib::Stream& stream, const std::string& remoteAddr, int remotePort,
                                const std::string& localAddr, int localPort, bool closeConnection,
                                bool& connectionClosed) {
    return process_request(stream, remoteAddr, remotePort, localAddr, localPort, closeConnection, connectionClosed,
                           [this](httplib::Request& req) {
                               originForm(req);
                               holdMultipartType(req);
                               reserveDeclaredBody(req, payload_max_length_);
                           });
}

void ServerCore::reserveDeclaredBody(httplib::Request& req, std::size_t maxBodyBytes) {
    const std::uint64_t declared = req.get_header_value_u64("Content-Length");
    if (declared > 0 && declared <= maxBodyBytes) req.body.reserve(static_cast<std::size_t>(declared));
}

void ServerCore::originForm(httplib::Request& req) {
    const std::size_t scheme = req.target.find("://");
    if (scheme == std::string::npos || req.target.find('/') < scheme) return;
    std::string lowered = req.target.substr(0, scheme);
    std::transform(lowered.begin(), lowered.end(), lowered.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (lowered != "http" && lowered != "https") return;
    const std::size_t authority = scheme + 3;
    const std::size_t pathStart = std::min(req.target.find_first_of("/?", authority), req.target.size());
    const std::string host = req.target.substr(authority, pathStart - authority);
    std::string origin = req.target.substr(pathStart);
    if (origin.empty() || origin.front() != '/') origin.insert(0, "/");
    req.target = origin;
    req.path = httplib::decode_path_component(origin.substr(0, origin.find('?')));
    req.headers.erase("Host");
    req.headers.emplace("Host", host);
}

bool ServerCore::process_and_close_socket(socket_t sock) {
    onAccepted(sock);
    return true;
}

bool AcceptingThreadQueue::enqueue(std::function<void()> fn) {
    fn();
    return true;
}

}  // namespace phongd
