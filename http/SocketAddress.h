#pragma once
// The numeric address and port at either end of a connected TCP socket, as a
// request's log line and remote_addr give them ("127.0.0.1", "::1").
//
// phongd's own, rather than httplib's detail functions: cpp-httplib's
// implementation is compiled in a unit of its own (cmake/HttplibSplit.cmake),
// and its header declares only the public interface.
#include <string>

namespace phongd {

// Each leaves ip and port as they are where the socket has no such address
// (closed, or not IPv4 or IPv6).
void peerAddress(int fd, std::string& ip, int& port);
void localAddress(int fd, std::string& ip, int& port);

}  // namespace phongd
