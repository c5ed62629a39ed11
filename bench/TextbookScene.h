#pragma once
// The textbook sphere of docs/textbook-sphere.json, which the benchmarks time.
#include "SceneParser.h"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#ifndef PHONGD_TEXTBOOK_SCENE
#error "PHONGD_TEXTBOOK_SCENE must name docs/textbook-sphere.json"
#endif

namespace phongd::bench {

inline Scene loadTextbookScene() {
    std::ifstream file(PHONGD_TEXTBOOK_SCENE);
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    ParseResult parsed = parseScene(text, Limits{});
    if (!parsed.ok()) throw std::runtime_error("the textbook scene does not parse: " PHONGD_TEXTBOOK_SCENE);
    return *parsed.scene;
}

}  // namespace phongd::bench
