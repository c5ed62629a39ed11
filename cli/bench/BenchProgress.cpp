#include "BenchProgress.h"

#include "Milliseconds.h"

#include <cmath>

namespace phongd {

namespace {

std::string minutesSeconds(double seconds) {
    const long whole = std::lround(std::max(seconds, 0.0));
    char text[32];
    std::snprintf(text, sizeof text, "%ld:%02ld", whole / 60, whole % 60);
    return text;
}

}  // namespace

BenchProgress::BenchProgress(std::FILE* out, int total, bool interactive)
    : m_out(out), m_total(total), m_interactive(interactive), m_start(std::chrono::steady_clock::now()) {}

std::string BenchProgress::timeLeft() const {
    // The runs so far, averaged: runs differ (levels, samples), so it is an
    // estimate, and says so.
    if (m_done == 0) return "time left unknown";
    const double elapsed = millisecondsSince(m_start) / 1000.0;
    return "about " + minutesSeconds(elapsed / m_done * (m_total - m_done)) + " left";
}

void BenchProgress::drawBar(const std::string& what) {
    constexpr int kWidth = 30;
    const int filled = m_total > 0 ? m_done * kWidth / m_total : kWidth;
    std::string bar(std::size_t(filled), '#');
    bar.append(std::size_t(kWidth - filled), '.');
    // \r and erase-to-end-of-line: the bar is redrawn in place.
    std::fprintf(m_out, "\r\033[K[%s] %d/%d  %s elapsed, %s  %s", bar.c_str(), m_done, m_total,
                 minutesSeconds(millisecondsSince(m_start) / 1000.0).c_str(), timeLeft().c_str(), what.c_str());
    std::fflush(m_out);
}

void BenchProgress::starting(const std::string& what) {
    if (m_interactive) drawBar(what);
}

void BenchProgress::finished(const std::string& what, const std::string& result) {
    ++m_done;
    if (m_interactive) {
        drawBar(what + ": " + result);
        return;
    }
    std::fprintf(m_out, "phongd bench: %d/%d %s: %s (%s)\n", m_done, m_total, what.c_str(), result.c_str(),
                 timeLeft().c_str());
    std::fflush(m_out);
}

void BenchProgress::close() {
    if (m_interactive) {
        std::fprintf(m_out, "\n");
        std::fflush(m_out);
    }
}

}  // namespace phongd
