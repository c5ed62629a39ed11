#pragma once
// The time a request's parse may take, and whether its client is still there.
//
// The parse (JSON, base64, mesh files) runs on the thread that read the
// request, before any render job exists; it must stop at the request's
// deadline or once the client has gone, like a frame does. A WorkBudget::Scope
// makes a budget the current one for its thread, and the parser and loaders
// call checkWorkBudget() between units of work (JSON values, lines, faces,
// base64 quanta). Where the budget is spent, checkWorkBudget() throws
// WorkBudgetSpent, which unwinds the parse (everything it built is RAII) to
// the caller that set the scope. Without a scope (the CLI, the tests of the
// parser, the fuzz targets) it does nothing.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>

namespace phongd {

struct WorkBudgetSpent : std::runtime_error {
    enum class Reason { Deadline, ClientGone };
    explicit WorkBudgetSpent(Reason why);
    Reason reason;
};

class WorkBudget {
public:
    using Clock = std::chrono::steady_clock;

    // clientGone: asked at most every kClientCheck (it may cost a system call).
    WorkBudget(Clock::time_point deadline, std::function<bool()> clientGone);

    // Throws WorkBudgetSpent once the deadline has passed or the client has
    // gone. Cheap: it reads the clock only every kStride calls.
    void check();
    // `units` units at once, as that many calls of check() would count them:
    // the clock is read at each stride's last unit, as there.
    void check(std::uint64_t units);
    // The units of work counted by check(), for tests that assert by work.
    std::uint64_t checks() const { return m_checks; }

    // Makes budget the current one of this thread for the scope's life.
    class Scope {
    public:
        explicit Scope(WorkBudget& budget);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        WorkBudget* m_previous;
    };

    // A unit of work this small (a JSON value, an OBJ line) takes well under a
    // microsecond: 4096 of them are a few milliseconds at most.
    static constexpr std::uint64_t kStride = 4096;
    static constexpr std::chrono::milliseconds kClientCheck{25};

private:
    Clock::time_point m_deadline;
    std::function<bool()> m_clientGone;
    Clock::time_point m_lastClientCheck;
    bool m_askedClient = false;
    std::optional<WorkBudgetSpent::Reason> m_spent;
    std::uint64_t m_checks = 0;
};

// One unit of work of the current thread's budget, if it has one.
void checkWorkBudget();
// `units` units at once: for a loop whose units are too small to pay a call
// each (an inline mesh's numbers).
void checkWorkBudget(std::uint64_t units);

}  // namespace phongd
