#pragma once
// Helpers shared by phongd's tests.
#include "SceneParser.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace phongd::test {

// The whole of a scene file the test needs; fails the test when it is missing.
inline std::string readSceneFile(const std::string& directory, const std::string& name) {
    std::ifstream file(directory + "/" + name + ".json");
    EXPECT_TRUE(file) << directory << "/" << name << ".json";
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// Parses a scene that the test expects to be valid; fails the test otherwise.
inline Scene sceneFrom(const std::string& json) {
    ParseResult result = parseScene(json, Limits{});
    std::string why;
    if (result.syntax) why = "syntax: " + result.syntax->message;
    for (const FieldProblem& problem : result.problems) why += problem.pointer + ": " + problem.detail + "; ";
    EXPECT_TRUE(result.ok()) << why;
    return result.ok() ? *result.scene : Scene{};
}

// The pointers of a parse result's problems, joined, for readable assertions.
inline std::string pointersOf(const ParseResult& result) {
    std::string text;
    for (const FieldProblem& problem : result.problems) text += problem.pointer + " (" + problem.detail + ")\n";
    return text;
}

}  // namespace phongd::test
