#include "BudgetedObjReader.h"

#include "WorkBudget.h"

#include <algorithm>
#include <istream>
#include <streambuf>

namespace phongd {

namespace {

// A read-only view of text, handed to the reader kWindow bytes at a time: each
// refill is a unit of work, so the clock is read every kStride × kWindow bytes
// (1 MiB: tens of milliseconds of tinyobjloader's parse at most).
class BudgetedTextBuffer : public std::streambuf {
public:
    explicit BudgetedTextBuffer(std::string_view text) : m_text(text) {}

protected:
    int_type underflow() override {
        if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
        if (m_next >= m_text.size()) return traits_type::eof();
        checkWorkBudget();
        // The streambuf interface takes char*; the reader never writes through it.
        char* begin = const_cast<char*>(m_text.data()) + m_next;
        const std::size_t length = std::min(kWindow, m_text.size() - m_next);
        m_next += length;
        setg(begin, begin, begin + length);
        return traits_type::to_int_type(*gptr());
    }

private:
    static constexpr std::size_t kWindow = 256;
    std::string_view m_text;
    std::size_t m_next = 0;
};

}  // namespace

bool BudgetedObjReader::parse(std::string_view obj, tinyobj::MaterialReader* materials, bool triangulate) {
    BudgetedTextBuffer objBuffer(obj);
    std::istream objStream(&objBuffer);
    // istream::peek(), which the reader's line loop calls, would otherwise
    // swallow the budget's exception and read it as the end of the text.
    objStream.exceptions(std::ios::badbit);
    // As ObjReader::ParseFromString does it, vertex colours off.
    return tinyobj::LoadObj(&m_attrib, &m_shapes, &m_materials, &m_warning, &m_error, &objStream, materials,
                            triangulate, false);
}

}  // namespace phongd
