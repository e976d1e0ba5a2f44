#include "tyndall/peers/peer_settings.h"

namespace tyndall::peers {

const char* methodName(PeerMethod method) {
    return method == PeerMethod::RayMarch ? "march" : "froxel";
}

bool parseMethodName(const std::string& name, PeerMethod* method) {
    if (name == "march") {
        *method = PeerMethod::RayMarch;
        return true;
    }
    if (name == "froxel") {
        *method = PeerMethod::Froxel;
        return true;
    }
    return false;
}

std::string settingLabel(const PeerSetting& s) {
    if (s.method == PeerMethod::RayMarch) return "march " + std::to_string(s.steps);
    std::string label =
        "froxel " + std::to_string(s.tilePixels) + "px x" + std::to_string(s.slices);
    if (s.temporalFrames > 0) label += " t" + std::to_string(s.temporalFrames);
    return label;
}

void froxelGrid(const PeerSetting& s, uint32_t width, uint32_t height, uint32_t grid[3]) {
    const uint32_t tile = s.tilePixels > 0 ? s.tilePixels : 1;
    grid[0] = (width + tile - 1) / tile;
    grid[1] = (height + tile - 1) / tile;
    grid[2] = s.slices;
}

std::string settingError(const PeerSetting& s) {
    if (s.method == PeerMethod::RayMarch) {
        if (s.steps < 1 || s.steps > 4096) return "PeerSetting::steps must be in [1, 4096]";
        return "";
    }
    if (s.method != PeerMethod::Froxel) return "PeerSetting::method is not a PeerMethod";
    if (s.tilePixels < 1 || s.tilePixels > 256)
        return "PeerSetting::tilePixels must be in [1, 256]";
    if (s.slices < 2 || s.slices > 1024) return "PeerSetting::slices must be in [2, 1024]";
    if (s.temporalFrames == 1 || s.temporalFrames > 256)
        return "PeerSetting::temporalFrames must be 0 (off) or in [2, 256]";
    return "";
}

std::vector<PeerSetting> settingLadder(PeerMethod method, bool full) {
    std::vector<PeerSetting> ladder;
    if (method == PeerMethod::RayMarch) {
        const uint32_t steps[] = {8, 16, 32, 64, 128, 256, 512, 1024};
        for (uint32_t n : steps)
            if (full || n == 64) ladder.push_back({PeerMethod::RayMarch, n, 12, 64, 0});
        return ladder;
    }
    // Cell side and slices together, coarse to fine; 12 px x 64 is Unreal's and Frostbite's
    // usual 160 x 90 x 64 at 1080p. The finest (4 px x 192) is 480 x 270 x 192 cells, 400 MB.
    const uint32_t grids[][2] = {{24, 32}, {16, 48}, {12, 64}, {8, 96}, {6, 128}, {4, 192}};
    // The temporal grid follows its single-frame one: the same cells and one more pass's worth
    // of work (the history's read and copy).
    for (const auto& g : grids) {
        if (!full && g[0] != 12) continue;
        ladder.push_back({PeerMethod::Froxel, 64, g[0], g[1], 0});
        if (full && g[0] == 12)
            ladder.push_back({PeerMethod::Froxel, 64, g[0], g[1], kTemporalFrames});
    }
    return ladder;
}

} // namespace tyndall::peers
