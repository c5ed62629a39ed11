#pragma once
// Why a render failed. Kind decides the HTTP status; the message is for logs,
// never for clients, except a Scene error whose pointer and detail describe
// the client's own input.
#include <stdexcept>
#include <string>

namespace phongd {

class RenderError : public std::runtime_error {
public:
    enum class Kind {
        Scene,        // the scene asks for more than the limits allow (422)
        OutOfMemory,  // GL could not allocate (503: retry later, or smaller)
        Expired,      // stopped at its deadline (504)
        Cancelled,    // stopped because nobody waits for it any more
        Internal,     // a bug or a broken driver (500)
    };

    RenderError(Kind kind, const std::string& message, std::string pointer = "")
        : std::runtime_error(message), m_kind(kind), m_pointer(std::move(pointer)) {}

    Kind kind() const { return m_kind; }
    const std::string& pointer() const { return m_pointer; }

private:
    Kind m_kind;
    std::string m_pointer;
};

}  // namespace phongd
