#include "WorkBudget.h"

namespace phongd {

namespace {
thread_local WorkBudget* t_budget = nullptr;
}

WorkBudgetSpent::WorkBudgetSpent(Reason why)
    : std::runtime_error(why == Reason::Deadline ? "the request's deadline passed" : "the client went away"),
      reason(why) {}

WorkBudget::WorkBudget(Clock::time_point deadline, std::function<bool()> clientGone)
    : m_deadline(deadline), m_clientGone(std::move(clientGone)) {}

void WorkBudget::check() {
    // Once spent, spent: a caller that swallowed the first throw gets the next.
    if (m_spent) throw WorkBudgetSpent(*m_spent);
    if (++m_checks % kStride != 0) return;
    const Clock::time_point now = Clock::now();
    if (now >= m_deadline) m_spent = WorkBudgetSpent::Reason::Deadline;
    // The first stride asks at once; later ones at most every kClientCheck.
    if (m_clientGone && (!m_askedClient || now - m_lastClientCheck >= kClientCheck)) {
        m_askedClient = true;
        m_lastClientCheck = now;
        if (m_clientGone()) m_spent = WorkBudgetSpent::Reason::ClientGone;
    }
    if (m_spent) throw WorkBudgetSpent(*m_spent);
}

void WorkBudget::check(std::uint64_t units) {
    while (units > 0) {
        const std::uint64_t untilStride = kStride - m_checks % kStride;
        if (units < untilStride) {
            if (m_spent) throw WorkBudgetSpent(*m_spent);
            m_checks += units;
            return;
        }
        // Up to the stride's last unit, which check() counts and looks at the clock for.
        m_checks += untilStride - 1;
        units -= untilStride;
        check();
    }
}

WorkBudget::Scope::Scope(WorkBudget& budget) : m_previous(t_budget) { t_budget = &budget; }

WorkBudget::Scope::~Scope() { t_budget = m_previous; }

void checkWorkBudget() {
    if (t_budget) t_budget->check();
}

void checkWorkBudget(std::uint64_t units) {
    if (t_budget) t_budget->check(units);
}

}  // namespace phongd
