// A case folder on disk (docs/conformance.md): the scene, the manifest, the baked inputs and the
// stored references, and the file names they have.
#pragma once

#include <string>
#include <vector>

#include "tyndall/image/image.h"
#include "tyndall/scene/scene.h"
#include "tyndall/suite/manifest.h"

namespace tyndall::suite {

constexpr const char* kSceneFile = "scene.scene";
constexpr const char* kManifestFile = "case.manifest";
constexpr const char* kInputsDir = "inputs";
constexpr const char* kReferenceDir = "reference";
constexpr const char* kDepthFile = "depth.exr";         // float
constexpr const char* kColourFile = "colour.exr";       // half
constexpr const char* kInScatterFile = "inscatter.exr"; // Provenance::referencePixel
constexpr const char* kTransmittanceFile = "transmittance.exr";
constexpr const char* kCompositeFile = "composite.exr"; // half
// inputs/shadow<i>.exr (float) for each light i with a shadow map.
std::string shadowFileName(size_t lightIndex);

struct CaseData {
    std::string name; // the folder's name
    std::string dir;  // the folder
    scene::Scene scene;
    std::string sceneText; // the scene file's bytes (hashed into the provenance)
    Manifest manifest;
    image::Image depth, colour;
    std::vector<image::Image> shadowMaps;   // parallel to scene.lights; empty when unshadowed
    std::vector<ShadowMapDesc> shadowDescs; // parallel to scene.lights (scene::shadowMapDesc)
    image::Image inScatter, transmittance, composite; // the references
};

// Names of the case folders under `casesDir` (those holding a scene file), sorted.
bool listCases(const std::string& casesDir, std::vector<std::string>* names, std::string* error);

// Reads the scene, the manifest, the stored inputs and references of one case; checks each
// image's size against the scene in its file's header before reading it, every image's values
// and the manifest's eps (checkCaseData, case_checks.h), and that the manifest's provenance
// matches the scene file.
// Errors name the file and, for manifests, the line and field. Never throws.
bool loadCase(const std::string& casesDir, const std::string& name, CaseData* data,
              std::string* error);

bool readTextFile(const std::string& path, std::string* text, std::string* error);
bool writeTextFile(const std::string& path, const std::string& text, std::string* error);

} // namespace tyndall::suite
