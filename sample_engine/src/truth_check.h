// The ground-truth check of one frame: the engine's own depth and GPU shadow maps read back, the
// same viewer, medium and lights handed to the CPU integrator (tyndall::truth, canonical
// shadow-map visibility), and Tyndall's in-scattering texture compared against it. This file is
// the only place the sample engine uses the conformance libraries beyond loading the scene
// (tyndall::scene) and writing images (tyndall::image).
#pragma once

#include <string>

#include "offscreen.h"
#include "renderer.h"

namespace engine {

struct TruthReadbacks {
    Readback depth, sun, lamps[kLampCount], spot, inScatter;
};

// Records the copies of the frame just recorded into `cmd` (the renderer was created with
// separateOutputs). The images go back to the layouts the next frame expects.
bool recordTruthReadbacks(Renderer& renderer, VkCommandBuffer cmd, TruthReadbacks* readbacks,
                          std::string* error);

struct TruthResult {
    double smape = 0.0, p99 = 0.0, p50 = 0.0;
    double truthSeconds = 0.0;
    double maxRelativeErrorBound = 0.0;
    // Pixels whose true in-scattering the shadows lower by 20 % or more: the shafts' share.
    double shadowedFraction = 0.0;
};
// After the frame's fence: integrates the truth and compares. Writes truth.exr, tyndall.exr and
// their PNG previews into outDir when it is not empty.
bool runTruthCheck(const Renderer& renderer, const TruthReadbacks& readbacks,
                   const std::string& outDir, TruthResult* result, std::string* error);
void destroyTruthReadbacks(Gpu& gpu, TruthReadbacks* readbacks);

} // namespace engine
