// Blessing a case: bake its scene (deterministic), store the inputs, make the references with the
// ground-truth integrator from exactly the stored (EXR-quantized) inputs, and record how in the
// manifest. Hand-written manifest lines (note, tags, tolerances, comments) are kept byte for byte.
#pragma once

#include <string>

#include "tyndall/image/image.h"
#include "tyndall/suite/manifest.h"
#include "tyndall/truth/integrator.h"

namespace tyndall::suite {

struct BlessOptions {
    double relativeTolerance = 1e-6; // truth::Options::relativeTolerance
    // Storage of reference/inscatter.exr and transmittance.exr. Half's relative rounding (2^-11)
    // is 20 times below the tightest relative tolerance (1 %), so half suffices and halves the
    // repository's size.
    image::ExrPixel referencePixel = image::ExrPixel::Half;
    unsigned threads = 0;  // 0: hardware concurrency
    std::string blessedAt; // ISO 8601 UTC; empty: now
};

// The metric radiance floor bless writes (docs/conformance.md): a thousandth of the reference's
// mean in-scatter, or 1e-9 W·m⁻²·sr⁻¹ when that is 0 (a case with no medium).
double radianceFloor(const image::Image& referenceInScatter);

// The manifest a case starts from when it has none: the note from the scene file's leading
// comment, the default tolerances of docs/conformance.md.
Manifest defaultManifest(const std::string& sceneText);

// Blesses `casesDir/name`. On success *blessed holds the manifest as written. Never throws.
bool blessCase(const std::string& casesDir, const std::string& name, const BlessOptions& options,
               Manifest* blessed, std::string* error);

// Frames of the ground truth for a scene's baked inputs: the lights' canonical (shadow-map)
// visibility where they have a map, none where not. The pointers in `lights` refer into
// shadowMaps; both must outlive the integration.
bool integrateTruth(const scene::Scene& scene, const ViewerDesc& viewer, const image::Image& depth,
                    const std::vector<image::Image>& shadowMaps,
                    const std::vector<ShadowMapDesc>& shadowDescs, const truth::Options& options,
                    truth::Result* result, std::string* error);

// The composite the references store: colour · T + L per sample.
image::Image composite(const image::Image& colour, const image::Image& transmittance,
                       const image::Image& inScatter);

} // namespace tyndall::suite
