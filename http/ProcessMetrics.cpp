#include "ProcessMetrics.h"

#include <dirent.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace phongd {

namespace {

std::string readText(const char* path) {
    std::ifstream file(path);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// /proc/self/stat's fields after the command's name, which may hold spaces
// and parentheses of its own: fields()[0] is field 3 of proc(5), "state".
std::vector<std::string> statFields() {
    const std::string stat = readText("/proc/self/stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) return {};
    std::istringstream rest(stat.substr(close + 1));
    return std::vector<std::string>(std::istream_iterator<std::string>(rest), std::istream_iterator<std::string>());
}

// The system's boot time in seconds since the epoch (/proc/stat's btime).
double bootTimeSeconds() {
    std::istringstream lines(readText("/proc/stat"));
    std::string line;
    while (std::getline(lines, line)) {
        if (line.rfind("btime ", 0) == 0) return std::stod(line.substr(6));
    }
    return 0.0;
}

int openDescriptors() {
    DIR* folder = opendir("/proc/self/fd");
    if (!folder) return -1;
    int count = 0;
    while (const dirent* entry = readdir(folder)) {
        if (entry->d_name[0] != '.') ++count;
    }
    closedir(folder);
    return count - 1;  // the folder's own descriptor, open while it is read
}

void family(std::string& text, const char* name, const char* type, const char* help, double value) {
    char line[256];
    std::snprintf(line, sizeof line, "# HELP %s %s\n# TYPE %s %s\n%s %.17g\n", name, help, name, type, name, value);
    text += line;
}

}  // namespace

std::string processMetricsText() {
    const std::vector<std::string> fields = statFields();
    // proc(5) numbers the fields from 1; fields[0] is field 3.
    const auto field = [&fields](std::size_t number) { return std::stod(fields.at(number - 3)); };
    if (fields.size() < 22) return {};
    const double ticks = double(sysconf(_SC_CLK_TCK));
    const double pageBytes = double(sysconf(_SC_PAGESIZE));
    std::string text;
    family(text, "process_cpu_seconds_total", "counter", "user and system CPU time spent, in seconds",
           (field(14) + field(15)) / ticks);
    family(text, "process_resident_memory_bytes", "gauge", "resident memory size, in bytes", field(24) * pageBytes);
    family(text, "process_virtual_memory_bytes", "gauge", "virtual memory size, in bytes", field(23));
    family(text, "process_start_time_seconds", "gauge", "start time of the process since the epoch, in seconds",
           bootTimeSeconds() + field(22) / ticks);
    if (const int open = openDescriptors(); open >= 0) {
        family(text, "process_open_fds", "gauge", "open file descriptors (each client connection holds one)", open);
    }
    if (rlimit limit{}; getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        family(text, "process_max_fds", "gauge", "the limit on open file descriptors", double(limit.rlim_cur));
    }
    family(text, "process_threads", "gauge", "threads of the process (each open connection has one)", field(20));
    return text;
}

}  // namespace phongd
