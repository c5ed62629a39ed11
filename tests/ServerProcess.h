#pragma once
// Starts the real `phongd serve` on a free loopback port for a test, and talks
// to it: with curl (as a user would) and with raw bytes on a socket (for the
// requests curl will not send).
#include <map>
#include <string>
#include <vector>

namespace phongd::test {

struct HttpAnswer {
    int status = 0;
    std::map<std::string, std::string> headers;  // names lower-cased; repeated names: the last
    std::string body;
    bool hasHeader(const std::string& lowerName) const { return headers.count(lowerName) != 0; }
    std::string header(const std::string& lowerName) const {
        auto it = headers.find(lowerName);
        return it == headers.end() ? "" : it->second;
    }
};

// The textbook sphere of the README (docs/textbook-sphere.json), as text.
const std::string& textbookSphereScene();

class ServerProcess {
public:
    // Extra flags for `phongd serve`; --host 127.0.0.1 --port 0 are added.
    explicit ServerProcess(std::vector<std::string> flags = {});
    ~ServerProcess();  // SIGTERM, then waits for the process
    ServerProcess(const ServerProcess&) = delete;
    ServerProcess& operator=(const ServerProcess&) = delete;

    int port() const { return m_port; }
    std::string url(const std::string& path) const;
    bool alive() const;
    std::string log() const;  // everything the server wrote on stderr so far
    // The first whole log line containing text. A request's line is written
    // once its answer has gone, so it may come a moment after the client has
    // the answer: this waits for it, up to timeoutMs (a loaded machine can
    // take seconds), and returns "" if it never comes.
    std::string logLineWith(const std::string& text, int timeoutMs = 20000) const;
    // Scrapes /metrics until the unlabelled sample `name` is at least atLeast
    // (a job has started, a body is being held): what a test waits for
    // instead of sleeping a guess. False if it is not within timeoutMs.
    bool waitForMetric(const std::string& name, double atLeast, int timeoutMs = 20000) const;
    // Resident memory of the server process, from /proc, in KiB.
    long residentKiB() const;

    // curl with these arguments (the URL among them); body and headers captured.
    HttpAnswer curl(const std::vector<std::string>& arguments) const;
    // POST a scene (JSON text) to /v1/render with curl.
    HttpAnswer render(const std::string& sceneJson, const std::string& path = "/v1/render") const;
    // Sends bytes as they are and reads until the server closes or timeoutMs passes.
    HttpAnswer raw(const std::string& bytes, int timeoutMs = 5000, std::size_t* bytesReceived = nullptr,
                   bool halfClose = true) const;
    // The same, returning every byte received. halfClose: shut down the sending
    // side after the bytes (a server that drains sees the end at once; phongd
    // takes it for a client that has gone).
    std::string exchange(const std::string& bytes, int timeoutMs = 5000, bool halfClose = true) const;
    // Everything the peer sends on fd until it closes (or fd's read timeout passes).
    static std::string readUntilClosed(int fd);
    // A connected socket to the server (-1 on failure), with timeoutMs on its reads and writes.
    int connectSocket(int timeoutMs = 5000) const;

    int pid() const { return m_pid; }
    void signal(int number) const;
    // Waits up to timeoutMs for the process to exit: its exit status, or -1
    // (still running) or -2 (killed by a signal).
    int waitForExit(int timeoutMs);

private:
    int m_pid = -1;
    int m_port = 0;
    std::string m_logPath;
    std::string m_scratch;  // a folder for curl's files
};

}  // namespace phongd::test
