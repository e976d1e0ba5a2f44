// Whole-scene checks the parser runs once every statement is read (the camera may follow the
// lights, and a shadow map's frames depend on the camera): the resource limits (limits.h) and the
// SDK's own validation of every descriptor the scene implies. Each failure names the statement's
// line, as field-by-field errors do.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tyndall/scene/scene.h"
#include "tyndall/status.h"

namespace tyndall::scene {

// Where the statements the checks blame were, 0 for a statement the file does not have.
struct StatementLines {
    size_t camera = 0;
    std::vector<size_t> light;  // parallel to Scene::lights
    std::vector<size_t> shadow; // parallel to Scene::lights; 0: the light has no shadow line
};

// Null `lines`: messages without a line (a scene built in code).
bool checkLimits(const Scene& scene, const StatementLines* lines, const std::string& source,
                 std::string* error);
bool checkWithSdk(const Scene& scene, const StatementLines& lines, const std::string& source,
                  std::string* error);

// A MessageCallback for the SDK's checks that keeps its first error in the std::string at
// `userData` (the checks report every failed field; the first names the cause).
void collectFirstError(Severity severity, const char* text, void* userData);

// "<source>:<line>: <keyword>: <what>", or "<source>: <what>" for line 0 (just <what> when
// `source` is empty too).
std::string lineMessage(const std::string& source, size_t line, const char* keyword,
                        const std::string& what);

} // namespace tyndall::scene
