// The point-light table's compute pass (backends/vulkan/src/lights/point_table.h) against the
// core's double-precision table (sdk/src/lights/point_light.h), node by node. The pass is not
// part of a frame yet, so the test drives the backend's function table directly (createResources,
// a BeginAccumulation pass that writes the view constants) and calls recordPointTable on the
// context's resources: internal headers of the backend and the core, hence its own executable.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <string>
#include <utility>

#include <catch2/catch.hpp>

#include "backend_state.h"       // backends/vulkan/src
#include "frame_plan.h"          // sdk/src: makeViewConstants, as the core fills the view block
#include "lights/point_light.h"  // sdk/src: buildPointLightLut
#include "lights/point_table.h"  // backends/vulkan/src
#include "test_support.h"

namespace tyndall {
namespace {

constexpr uint32_t kSize = 16;
constexpr double kUnitRoundoff = 0x1p-24; // u: fp32 rounds to nearest within u relative

// The tolerance of one term, per row j, in units of the row's G(π/2, τ_j) (the largest value of
// the row: G increases along β). First-order rounding bounds of the pass (point_table.comp), each
// relative to the nodes' G, plus the quadrature's truncation:
// - summation, 27 u: the reference's own rounding to float (1 u); the Gauss sums, 6 points per
//   piece, 11 pieces per end interval and the scale by h (19 u of each interval's integral, and
//   the intervals sum to G); the workgroup prefix sum, a tree of depth 7 (7 u).
// - the exponential, 30 u: GLSL's exp is within 3 + 2|x| ulp (2 u each), x = τ tan β is
//   formed in 4 roundings plus the sines' (~12 u relative, so 12 u · x absolute in the exponent);
//   with x e^{-x} <= (2/e) e^{-x/2} and G(β, τ/2) <= 2 G(β, τ) along the rows (G ≈ 2p(1)/τ
//   at large τ), the x-proportional part integrates to at most 16 u · 1.5 of G: 6 + 24 u.
// - the angle, 8 u: sin β and sin s from the Taylor polynomials (3 u), their squares
//   (1 - cos 2β = 2 sin² β etc., 7 u), cos 2β their difference (8 u of 1).
// - the phase function: the angle's error amplified by p's sensitivity to it, plus its own
//   roundings (10 u): isotropic none; Rayleigh 1 + cos²θ, 2 · 8 u; Henyey-Greenstein through
//   its denominator to the power 3/2, 1.5 · 8 u; Mie-hazy c⁸ and Mie-murky c³² with
//   c = (1 + cos θ) / 2, 8 · 8 u and 32 · 8 u (where the peak term dominates).
// - the quadrature, 1e-8 of G(π/2, τ): its truncation alone, measured in double precision for
//   every phase function, is at most 2.5e-9 (point_table.comp).
double tolerance(PhaseFunction function) {
    double sensitivity = 0.0;
    switch (function) {
    case PhaseFunction::Isotropic:
        sensitivity = 0.0;
        break;
    case PhaseFunction::Rayleigh:
        sensitivity = 2.0;
        break;
    case PhaseFunction::HenyeyGreenstein:
        sensitivity = 1.5;
        break;
    case PhaseFunction::MieHazy:
        sensitivity = 8.0;
        break;
    case PhaseFunction::MieMurky:
        sensitivity = 32.0;
        break;
    }
    const double roundings = 27.0 + 30.0 + sensitivity * 8.0 + 10.0;
    return roundings * kUnitRoundoff + 1e-8;
}

const char* phaseName(PhaseFunction function) {
    switch (function) {
    case PhaseFunction::Isotropic:
        return "isotropic";
    case PhaseFunction::Rayleigh:
        return "Rayleigh";
    case PhaseFunction::HenyeyGreenstein:
        return "Henyey-Greenstein";
    case PhaseFunction::MieHazy:
        return "Mie-hazy";
    case PhaseFunction::MieMurky:
        return "Mie-murky";
    }
    return "?";
}

struct Term {
    PhaseFunction function;
    float g;
};

MediumDesc mediumOf(std::initializer_list<Term> terms) {
    MediumDesc medium;
    medium.absorption = {0.01f, 0.01f, 0.01f};
    for (const Term& t : terms) {
        PhaseTerm& term = medium.phaseTerms[medium.phaseTermCount++];
        term.function = t.function;
        term.eccentricity = t.g;
        term.density = {0.02f, 0.03f, 0.04f};
    }
    return medium;
}

// The backend, one context's resources and a scene depth to begin frames with.
class TableFixture {
  public:
    TableFixture() {
        REQUIRE(vk::createBackend(gpu.initInfo(), &backend) == Status::Ok);
        BackendResourceDesc desc;
        desc.framebufferWidth = desc.framebufferHeight = kSize;
        desc.accumulationWidth = desc.accumulationHeight = kSize;
        desc.messageCallback = test::MessageLog::callback;
        desc.messageUserData = &log;
        REQUIRE(backend.createResources(backend.userData, desc, &resources) == Status::Ok);
        viewer = test::makeViewer({0, 0, 0}, {0, 0, -1}, 60.0, kSize, kSize, 0.5, 100.0);
        std::string error;
        const bool ok = vk::headless::createDepthImage(
            gpu.device, image::Image(kSize, kSize, 1, 1.0f),
            VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, &depth, &error);
        INFO(error);
        REQUIRE(ok);
    }
    ~TableFixture() { release(); }
    void release() {
        vk::headless::destroyImage(gpu.device, &depth);
        if (resources) backend.destroyResources(backend.userData, resources);
        resources = nullptr;
        vk::destroyBackend(&backend);
    }
    // Everything released, then the device: the layer must have reported nothing.
    void finish() {
        release();
        gpu.finish();
    }

    // A frame's BeginAccumulation with `medium`, then the table pass, twice (the second fill
    // waits on the first through the same barriers as a fill after a frame's reads); returns the
    // table, 4 channels.
    // falloff: the Fixed falloff's moment tables instead (6 blocks of 64 rows).
    image::Image fill(const MediumDesc& medium, bool falloff = false) {
        const GpuViewConstants constants = detail::makeViewConstants(viewer, medium);
        PassDesc begin;
        begin.kind = PassKind::BeginAccumulation;
        begin.view = &constants;
        begin.sceneDepth = &depth.texture;
        auto& view = *static_cast<vk::detail::View*>(resources);
        Status status = Status::Ok;
        std::string error;
        bool ok = gpu.device.submitAndWait(
            [&](VkCommandBuffer cmd) {
                status = backend.recordPass(backend.userData, resources, cmd, begin);
                vk::detail::recordPointTable(view, cmd);
                vk::detail::recordPointTable(view, cmd);
                if (falloff) {
                    vk::detail::recordFalloffTable(view, cmd);
                    vk::detail::recordFalloffTable(view, cmd);
                }
            },
            &error);
        REQUIRE(status == Status::Ok);
        const vk::detail::Target& target = falloff ? view.falloffTable : view.pointTable;
        vk::Texture table;
        table.image = target.image;
        table.view = target.view;
        table.format = vk::detail::kPointTableFormat;
        table.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        table.width = vk::detail::kPointTableDirections;
        table.height = vk::detail::kPointTableDistances * (falloff ? vk::detail::kFalloffMoments : 1);
        image::Image out;
        ok = ok && vk::headless::readback(gpu.device, table, 4, &out, &error);
        INFO(error);
        REQUIRE(ok);
        REQUIRE(gpu.device.validationMessages == 0);
        REQUIRE(log.errors.empty());
        return out;
    }

    test::Gpu gpu;
    test::MessageLog log;
    BackendInterface backend;
    void* resources = nullptr;
    ViewerDesc viewer;
    vk::headless::DeviceImage depth;
};

// The core's tables of the phase terms the cases use, built concurrently: the adaptive
// quadrature of the core's reference takes minutes for a lobe as narrow as g = 0.95.
class References {
  public:
    void request(const PhaseTerm& term) {
        const Key key{term.function, term.eccentricity};
        if (!futures_.count(key))
            futures_[key] = std::async(std::launch::async, [key] {
                return lights::buildPointLightLut(key.first, key.second);
            });
    }
    const lights::PointLightLut& get(const PhaseTerm& term) {
        const Key key{term.function, term.eccentricity};
        if (!tables_.count(key)) tables_[key] = futures_.at(key).get();
        return tables_[key];
    }

  private:
    using Key = std::pair<PhaseFunction, float>;
    std::map<Key, std::future<lights::PointLightLut>> futures_;
    std::map<Key, lights::PointLightLut> tables_;
};

// Every node of every term against the core's table; the measured error is printed.
void compare(const image::Image& table, const MediumDesc& medium, References& references) {
    const uint32_t n = lights::kPointLutDirections, m = lights::kPointLutDistances;
    REQUIRE(table.width == n);
    REQUIRE(table.height == m);
    for (uint32_t k = 0; k < 4; ++k) {
        const auto at = [&](uint32_t i, uint32_t j) {
            return table.data[(size_t(j) * n + i) * 4 + k];
        };
        if (k >= medium.phaseTermCount) { // unused terms are 0
            for (uint32_t j = 0; j < m; ++j)
                for (uint32_t i = 0; i < n; ++i) REQUIRE(at(i, j) == 0.0f);
            continue;
        }
        const PhaseTerm& term = medium.phaseTerms[k];
        const lights::PointLightLut& reference = references.get(term);
        const double allowed = tolerance(term.function);
        double worst = 0.0; // |GPU - reference| / G(π/2, τ_j)
        uint32_t worstNode[2] = {0, 0};
        for (uint32_t j = 0; j < m; ++j) {
            for (uint32_t i = 0; i < n; ++i) {
                INFO("term " << k << " node (" << i << ", " << j << ")");
                if (j == m - 1 || i == 0) { // τ = ∞ and β = 0: exactly 0
                    REQUIRE(at(i, j) == 0.0f);
                    continue;
                }
                const double rowMax = reference.values[size_t(j) * n + n - 1];
                const double error =
                    std::abs(double(at(i, j)) - reference.values[size_t(j) * n + i]) / rowMax;
                if (error > worst) worst = error, worstNode[0] = i, worstNode[1] = j;
            }
        }
        std::printf("point-light table, %s g = %g: max |GPU - CPU| = %.3g of G(pi/2, tau) "
                    "(%.1f u) at node (%u, %u); tolerance %.3g (%.0f u)\n",
                    phaseName(term.function), double(term.eccentricity), worst,
                    worst / kUnitRoundoff, worstNode[0], worstNode[1], allowed,
                    allowed / kUnitRoundoff);
        CHECK(worst <= allowed);
    }
}

} // namespace

TEST_CASE("point-light table: the compute pass matches the core's table at every node") {
    TableFixture f;
    struct Case {
        const char* name;
        MediumDesc medium;
    };
    const Case cases[] = {
        {"isotropic", mediumOf({{PhaseFunction::Isotropic, 0.0f}})},
        {"Rayleigh", mediumOf({{PhaseFunction::Rayleigh, 0.0f}})},
        {"HG 0.5", mediumOf({{PhaseFunction::HenyeyGreenstein, 0.5f}})},
        {"HG -0.3", mediumOf({{PhaseFunction::HenyeyGreenstein, -0.3f}})},
        {"HG 0.95", mediumOf({{PhaseFunction::HenyeyGreenstein, 0.95f}})},
        {"Mie-hazy", mediumOf({{PhaseFunction::MieHazy, 0.0f}})},
        {"Mie-murky", mediumOf({{PhaseFunction::MieMurky, 0.0f}})},
        // Four kinds at once, in an order unlike the single cases'.
        {"four terms", mediumOf({{PhaseFunction::MieMurky, 0.0f},
                                 {PhaseFunction::HenyeyGreenstein, -0.3f},
                                 {PhaseFunction::Rayleigh, 0.0f},
                                 {PhaseFunction::HenyeyGreenstein, 0.5f}})},
    };
    References references;
    for (const Case& c : cases)
        for (uint32_t k = 0; k < c.medium.phaseTermCount; ++k)
            references.request(c.medium.phaseTerms[k]);
    for (const Case& c : cases) {
        INFO(c.name);
        compare(f.fill(c.medium), c.medium, references);
    }
    f.finish();
}

TEST_CASE("falloff table: the compute pass matches the core's moment tables at every node") {
    // The same quadrature times the moment m_k(β) (|m_k| <= 1, formed from the same sines), so the
    // point table's tolerance per row, in units of the row's G(π/2, τ) (which bounds every
    // moment's integral): fixedFalloffLutErrorBound's rounding term assumes 8 u of it per node.
    TableFixture f;
    const MediumDesc media[] = {mediumOf({{PhaseFunction::Isotropic, 0.0f}}),
                                mediumOf({{PhaseFunction::HenyeyGreenstein, 0.5f},
                                          {PhaseFunction::Rayleigh, 0.0f}})};
    for (const MediumDesc& medium : media) {
        const image::Image table = f.fill(medium, true);
        const uint32_t n = lights::kPointLutDirections, m = lights::kPointLutDistances;
        REQUIRE(table.width == n);
        REQUIRE(table.height == m * vk::detail::kFalloffMoments);
        for (uint32_t term = 0; term < medium.phaseTermCount; ++term) {
            const PhaseTerm& t = medium.phaseTerms[term];
            const lights::PointLightLut g = lights::buildPointLightLut(t.function, t.eccentricity);
            double worst = 0.0;
            for (uint32_t moment = 1; moment < lights::kLutMoments; ++moment) {
                const lights::PointLightLut reference = lights::buildPointLightLut(
                    t.function, t.eccentricity, n, m, moment);
                for (uint32_t j = 0; j + 1 < m; ++j)
                    for (uint32_t i = 0; i < n; ++i) {
                        const size_t row = size_t(m) * (moment - 1) + j;
                        const double gpu = table.data[(row * n + i) * 4 + term];
                        const double rowMax = g.values[size_t(j) * n + n - 1];
                        worst = std::max(
                            worst, std::abs(gpu - reference.values[size_t(j) * n + i]) / rowMax);
                    }
                for (uint32_t i = 0; i < n; ++i) // τ = ∞: exactly 0
                    REQUIRE(table.data[((size_t(m) * (moment - 1) + m - 1) * n + i) * 4 + term] ==
                            0.0f);
            }
            std::printf("falloff table, %s g = %g: max |GPU - CPU| over the six moments = %.3g of "
                        "G(pi/2, tau) (%.1f u)\n",
                        phaseName(t.function), double(t.eccentricity), worst,
                        worst / kUnitRoundoff);
            CHECK(worst <= 8.0 * kUnitRoundoff);
        }
    }
    f.finish();
}

} // namespace tyndall
