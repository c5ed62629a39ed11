#pragma once
// tinyobjloader's ObjReader::ParseFromString, reading the text where it lies
// (no copy) through a stream that spends the thread's work budget
// (WorkBudget.h) as tinyobjloader reads it, so that its line loop, the bulk of
// an OBJ's parse, stops at the request's deadline or when the client leaves.
// Same accessors as tinyobj::ObjReader.
#include <tiny_obj_loader.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongd {

class BudgetedObjReader {
public:
    // False with Error() set where tinyobjloader refuses the text; throws
    // WorkBudgetSpent where the budget runs out first. `materials` reads each
    // library an "mtllib" line names (an inline "mtl", or a file set's).
    bool parse(std::string_view obj, tinyobj::MaterialReader* materials, bool triangulate);

    // The most faces tinyobjloader gathers in one group before it turns them
    // into a shape (an unchecked stretch): longer groups are split.
    static std::size_t facesPerGroup();

    const tinyobj::attrib_t& GetAttrib() const { return m_attrib; }
    const std::vector<tinyobj::shape_t>& GetShapes() const { return m_shapes; }
    const std::vector<tinyobj::material_t>& GetMaterials() const { return m_materials; }
    const std::string& Error() const { return m_error; }

private:
    tinyobj::attrib_t m_attrib;
    std::vector<tinyobj::shape_t> m_shapes;
    std::vector<tinyobj::material_t> m_materials;
    std::string m_warning;
    std::string m_error;
};

}  // namespace phongd
