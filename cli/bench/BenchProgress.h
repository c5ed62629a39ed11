#pragma once
// How far a long `phongd bench` sweep has got: on a terminal, one bar
// redrawn in place (count, elapsed, time left); otherwise one plain line per
// run, for logs.
#include <chrono>
#include <cstdio>
#include <string>

namespace phongd {

class BenchProgress {
public:
    // total: the runs planned. interactive: redraw one line (a terminal).
    BenchProgress(std::FILE* out, int total, bool interactive);

    // Before run `done + 1` starts, what it is ("textbook-sphere phong/32").
    void starting(const std::string& what);
    // After a run: what it gave ("4.12 ms, 2.0/255").
    void finished(const std::string& what, const std::string& result);
    // The sweep is over (stopped or not): ends the bar's line.
    void close();

    int done() const { return m_done; }

private:
    std::string timeLeft() const;
    void drawBar(const std::string& what);

    std::FILE* m_out;
    int m_total;
    bool m_interactive;
    int m_done = 0;
    std::chrono::steady_clock::time_point m_start;
};

}  // namespace phongd
