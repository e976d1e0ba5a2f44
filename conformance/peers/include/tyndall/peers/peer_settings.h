// The comparison methods ("peers") a team would otherwise ship for volumetric light, and the
// settings each is measured at: a per-pixel ray march (Bevy's volumetric fog) and a froxel grid
// (Unreal's and Frostbite's volumetric fog, Wronski 2014). They render the same medium, phase
// functions, lights and shadow maps as Tyndall, under docs/conventions.md, so their error against
// the suite's references and their cost can be charted beside Tyndall's presets
// (docs/benchmark.md "Peer methods"). Not part of the SDK.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tyndall::peers {

enum class PeerMethod : uint32_t {
    RayMarch, // N equal steps per pixel, jittered, one shadow-map visibility sample per step
    Froxel,   // a frustum-aligned grid, light injected per cell, integrated front to back
};

// One setting of one method. Plain values with their ranges; settingError names what is wrong.
struct PeerSetting {
    PeerMethod method = PeerMethod::RayMarch;
    uint32_t steps = 64; // RayMarch: steps per pixel, [1, 4096]
    // Froxel: pixels per cell side, [1, 256]: the grid is ceil(W / tile) x ceil(H / tile) cells
    // across (12 px: 160 x 90 at 1920 x 1080).
    uint32_t tilePixels = 12;
    uint32_t slices = 64; // Froxel: depth slices, [2, 1024], exponential in view depth
    // Froxel: temporal reprojection, 0 = off (one frame's samples), else [2, 256]: each frame
    // jitters the cells' sample points (Halton 2, 3, 5 over frames) and blends the injected grid
    // with the last frame's reprojected through the previous view-projection
    // (PeerRenderer::render). The value is the frames the suite and the benchmark render from a
    // reset history before measuring the last one's error (kTemporalFrames by default).
    uint32_t temporalFrames = 0;
};

// The frames a temporal froxel setting is measured after: 16, a full cycle of the blend's ramp
// (kHistoryWeight is reached at the 10th frame) and of the jitter's first 16 Halton points.
constexpr uint32_t kTemporalFrames = 16;
// The weight of the reprojected history in a temporal frame's blend, once the history holds
// enough frames: 0.9, Unreal's and Frostbite's usual (about 19 frames' effective average, so a
// change in the scene fades in over ~20 frames). A history of n frames weighs min(0.9, n/(n+1)):
// the plain average of the first frames, weight 0 on the first (the frame's own samples alone).
constexpr double kHistoryWeight = 0.9;

// "march", "froxel".
const char* methodName(PeerMethod method);
// "march" or "froxel" -> the method; false for anything else.
bool parseMethodName(const std::string& name, PeerMethod* method);

// A short label for reports: "march 64", "froxel 12px x64", "froxel 12px x64 t16" (temporal).
std::string settingLabel(const PeerSetting& setting);
// The grid of a froxel setting at a frame size: cells across, down, in depth.
void froxelGrid(const PeerSetting& setting, uint32_t width, uint32_t height, uint32_t grid[3]);

// Empty when the setting is usable, else what is out of range, naming the field.
std::string settingError(const PeerSetting& setting);

// The settings a run measures, cheapest first. full: the ladder (march 8 ... 1024 steps; froxel
// cells of 24 px x 32 slices ... 4 px x 192 slices, and 12 px x 64 with temporal reprojection
// over kTemporalFrames frames); otherwise the method's usual default (march 64; froxel 12 px x
// 64 slices, i.e. 160 x 90 x 64 at 1080p, single-frame).
std::vector<PeerSetting> settingLadder(PeerMethod method, bool full);

} // namespace tyndall::peers
