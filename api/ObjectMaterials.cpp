#include "ObjectMaterials.h"

#include <algorithm>

namespace phongd {

std::vector<const Material*> surfaceMaterials(const Object& object) {
    const auto* mesh = std::get_if<TriangleMesh>(&object.shape);
    if (!mesh || mesh->parts.empty()) return {&object.material};
    std::vector<const Material*> materials;
    materials.reserve(mesh->parts.size());
    for (const MeshPart& part : mesh->parts) materials.push_back(&part.material);
    return materials;
}

Material envelopeMaterial(const Object& object) {
    const std::vector<const Material*> materials = surfaceMaterials(object);
    Material envelope = *materials.front();
    envelope.colorTexture = nullptr;
    for (const Material* m : materials) {
        envelope.color = glm::max(envelope.color, m->color);
        envelope.specularColor = glm::max(envelope.specularColor, m->specularColor);
        envelope.ka = std::max(envelope.ka, m->ka);
        envelope.kd = std::max(envelope.kd, m->kd);
        envelope.ks = std::max(envelope.ks, m->ks);
        envelope.shininess = std::max(envelope.shininess, m->shininess);
    }
    return envelope;
}

bool hasColorTexture(const Object& object) {
    for (const Material* material : surfaceMaterials(object)) {
        if (material->colorTexture) return true;
    }
    return false;
}

}  // namespace phongd
