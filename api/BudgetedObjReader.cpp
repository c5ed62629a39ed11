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
//
// tinyobjloader gathers a group's faces in its line loop and turns them into
// its shape at the group's end (exportGroupsToShape), with no read of the text,
// so no look at the budget, meanwhile: for 3,990,000 faces in one group, some
// seconds. So after every kFacesPerGroup face lines the reader is handed an
// empty "g" line of ours at the next line start, which ends the group there;
// the faces, their materials and their order are the same (phongd reads no
// group names, and merges parts by material across groups).
class BudgetedTextBuffer : public std::streambuf {
public:
    explicit BudgetedTextBuffer(std::string_view text) : m_text(text) {}

    static constexpr std::size_t kFacesPerGroup = 65536;

protected:
    int_type underflow() override {
        if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
        if (m_splitNext) return handOutSplit();
        if (m_next >= m_text.size()) return traits_type::eof();
        checkWorkBudget();
        const std::size_t first = m_next;
        std::size_t end = std::min(first + kWindow, m_text.size());
        for (std::size_t i = first; i < end; ++i) {
            if (m_lineStart) {
                if (m_splitDue) {  // nothing of this line handed out yet: the split goes before it
                    end = i;
                    m_splitDue = false;
                    m_splitNext = true;
                    break;
                }
                m_lineStart = false;
                m_inLead = true;
            }
            const char c = m_text[i];
            if (c == '\n') {
                m_lineStart = true;
            } else if (m_inLead && c != ' ' && c != '\t' && c != '\r') {
                m_inLead = false;
                if (c == 'f' && ++m_faces % kFacesPerGroup == 0) m_splitDue = true;
            }
        }
        if (end == first) return handOutSplit();
        // The streambuf interface takes char*; the reader never writes through it.
        char* begin = const_cast<char*>(m_text.data()) + first;
        m_next = end;
        setg(begin, begin, begin + (end - first));
        return traits_type::to_int_type(*gptr());
    }

private:
    int_type handOutSplit() {
        m_splitNext = false;
        setg(m_split, m_split, m_split + sizeof m_split);
        return traits_type::to_int_type(*gptr());
    }

    static constexpr std::size_t kWindow = 256;
    std::string_view m_text;
    std::size_t m_next = 0;
    char m_split[3] = {'g', ' ', '\n'};  // tinyobjloader takes "g" only before a blank
    std::size_t m_faces = 0;
    bool m_lineStart = true;  // the next character begins a line
    bool m_inLead = false;    // in the blanks before a line's first word
    bool m_splitDue = false;  // a split goes before the next line
    bool m_splitNext = false; // the next refill hands out the split
};

}  // namespace

std::size_t BudgetedObjReader::facesPerGroup() { return BudgetedTextBuffer::kFacesPerGroup; }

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
