#include "ServerProcess.h"

#include "CliProcess.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#ifndef PHONGD_BINARY
#error "PHONGD_BINARY must name the phongd executable"
#endif

namespace phongd::test {

const std::string& textbookSphereScene() {
    static const std::string text = [] {
        std::ifstream file(PHONGD_TEXTBOOK_SCENE);
        return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    }();
    return text;
}


namespace {

std::string readFile(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

// Splits "HTTP/1.1 200 OK\r\nName: value\r\n..." into the status and headers;
// with several responses (curl -D after a 100 Continue) the last one counts.
void parseHead(const std::string& head, HttpAnswer& answer) {
    std::istringstream lines(head);
    std::string line;
    while (std::getline(lines, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.rfind("HTTP/", 0) == 0) {
            answer.headers.clear();
            const auto space = line.find(' ');
            answer.status = space == std::string::npos ? 0 : std::atoi(line.c_str() + space + 1);
        } else if (auto colon = line.find(':'); colon != std::string::npos) {
            std::string value = line.substr(colon + 1);
            value.erase(0, value.find_first_not_of(' '));
            answer.headers[lower(line.substr(0, colon))] = value;
        }
    }
}

std::string shellQuote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) {
        if (c == '\'') quoted += "'\\''";
        else quoted += c;
    }
    return quoted + "'";
}

}  // namespace

ServerProcess::ServerProcess(std::vector<std::string> flags) {
    char scratch[] = "/tmp/phongd-test-XXXXXX";
    if (!mkdtemp(scratch)) throw std::runtime_error("mkdtemp failed");
    m_scratch = scratch;
    m_logPath = m_scratch + "/server.log";

    std::vector<std::string> arguments = {"serve", "--host", "127.0.0.1", "--port", "0"};
    arguments.insert(arguments.end(), flags.begin(), flags.end());
    m_pid = startPhongd(arguments, "", "/dev/null", m_logPath);
    // Wait for the "listening" line, which carries the port.
    const std::regex listening(R"re("msg":"listening".*"port":([0-9]+))re");
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < giveUp) {
        std::smatch match;
        const std::string text = readFile(m_logPath);
        if (std::regex_search(text, match, listening)) {
            m_port = std::stoi(match[1]);
            return;
        }
        if (!alive()) throw std::runtime_error("phongd serve exited: " + text);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    throw std::runtime_error("phongd serve did not start listening: " + readFile(m_logPath));
}

ServerProcess::~ServerProcess() {
    if (m_pid > 0) {
        // Bounded: a server that does not stop on SIGTERM fails the test that
        // started it, with its log, instead of holding the suite until ctest's
        // timeout (one such hang was seen once, at a load of 10, and not again).
        kill(m_pid, SIGTERM);
        int status = 0;
        const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (waitpid(m_pid, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > giveUp) {
                kill(m_pid, SIGABRT);  // its stacks in the core, where cores are kept
                waitpid(m_pid, &status, 0);
                ADD_FAILURE() << "phongd serve did not exit within 60 s of SIGTERM; its log:\n" << readFile(m_logPath);
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }
    std::system(("rm -rf " + shellQuote(m_scratch)).c_str());
}

std::string ServerProcess::url(const std::string& path) const {
    return "http://127.0.0.1:" + std::to_string(m_port) + path;
}

bool ServerProcess::alive() const {
    int status = 0;
    return m_pid > 0 && waitpid(m_pid, &status, WNOHANG) == 0;
}

std::string ServerProcess::log() const { return readFile(m_logPath); }

std::string ServerProcess::logLineWith(const std::string& text, int timeoutMs) const {
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    for (;;) {
        const std::string all = log();
        const auto at = all.find(text);
        // Only a line already ended: the writer may be in the middle of it.
        if (at != std::string::npos && all.find('\n', at) != std::string::npos) {
            const auto begin = all.rfind('\n', at) + 1;
            return all.substr(begin, all.find('\n', at) - begin);
        }
        if (std::chrono::steady_clock::now() >= giveUp) return "";
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

bool ServerProcess::waitForMetric(const std::string& name, double atLeast, int timeoutMs) const {
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    for (;;) {
        std::istringstream lines(curl({"--max-time", "10", url("/metrics")}).body);
        std::string line;
        while (std::getline(lines, line)) {
            if (line.rfind(name + " ", 0) == 0 && std::stod(line.substr(name.size() + 1)) >= atLeast) return true;
        }
        if (std::chrono::steady_clock::now() >= giveUp) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

long ServerProcess::residentKiB() const {
    std::ifstream status("/proc/" + std::to_string(m_pid) + "/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
    }
    return -1;
}

HttpAnswer ServerProcess::curl(const std::vector<std::string>& arguments) const {
    static std::atomic<int> sequence{0};
    const std::string stem = m_scratch + "/curl-" + std::to_string(++sequence);
    std::string command = "curl -sS --max-time 60 -D " + shellQuote(stem + ".head") + " -o " + shellQuote(stem + ".body");
    for (const std::string& a : arguments) command += " " + shellQuote(a);
    command += " 2>" + shellQuote(stem + ".err");
    HttpAnswer answer;
    if (std::system(command.c_str()) != 0) {
        answer.status = -1;
        answer.body = readFile(stem + ".err");
        return answer;
    }
    parseHead(readFile(stem + ".head"), answer);
    answer.body = readFile(stem + ".body");
    std::remove((stem + ".head").c_str());
    std::remove((stem + ".body").c_str());
    std::remove((stem + ".err").c_str());
    return answer;
}

HttpAnswer ServerProcess::render(const std::string& sceneJson, const std::string& path) const {
    static std::atomic<int> sequence{0};
    const std::string scene = m_scratch + "/scene-" + std::to_string(++sequence) + ".json";
    std::ofstream(scene, std::ios::binary) << sceneJson;
    HttpAnswer answer = curl({"-X", "POST", "-H", "Content-Type: application/json", "--data-binary", "@" + scene,
                              url(path)});
    std::remove(scene.c_str());
    return answer;
}

int ServerProcess::connectSocket(int timeoutMs) const {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(m_port));
    inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
    if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
        close(fd);
        return -1;
    }
    timeval timeout{timeoutMs / 1000, (timeoutMs % 1000) * 1000};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
    return fd;
}

std::string ServerProcess::exchange(const std::string& bytes, int timeoutMs, bool halfClose) const {
    const int fd = connectSocket(timeoutMs);
    if (fd < 0) return "";
    // The server may answer and close before all is sent: that is a fine outcome.
    std::size_t sent = 0;
    while (sent < bytes.size()) {
        const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) break;
        sent += static_cast<std::size_t>(n);
    }
    if (halfClose) shutdown(fd, SHUT_WR);
    std::string received = readUntilClosed(fd);
    close(fd);
    return received;
}

std::string ServerProcess::readUntilClosed(int fd) {
    std::string received;
    char buffer[65536];
    for (;;) {
        const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
        if (n <= 0) break;
        received.append(buffer, static_cast<std::size_t>(n));
    }
    return received;
}

HttpAnswer ServerProcess::raw(const std::string& bytes, int timeoutMs, std::size_t* bytesReceived,
                              bool halfClose) const {
    HttpAnswer answer;
    const std::string received = exchange(bytes, timeoutMs, halfClose);
    if (bytesReceived) *bytesReceived = received.size();
    const auto headEnd = received.find("\r\n\r\n");
    parseHead(received.substr(0, headEnd), answer);
    if (headEnd != std::string::npos) answer.body = received.substr(headEnd + 4);
    return answer;
}

void ServerProcess::signal(int number) const {
    if (m_pid > 0) kill(m_pid, number);
}

int ServerProcess::waitForExit(int timeoutMs) {
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    for (;;) {
        int status = 0;
        if (m_pid > 0 && waitpid(m_pid, &status, WNOHANG) == m_pid) {
            m_pid = -1;
            return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
        }
        if (std::chrono::steady_clock::now() >= giveUp) return -1;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

}  // namespace phongd::test
