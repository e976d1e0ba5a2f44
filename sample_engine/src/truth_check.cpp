#include "truth_check.h"

#include "tyndall/image/metrics.h"
#include "tyndall/truth/integrator.h"

namespace engine {
namespace {
constexpr VkPipelineStageFlags2 kShadowReaders = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                                                 VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                                 VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

bool readShadow(Gpu& gpu, VkCommandBuffer cmd, const ShadowMap& map, Readback* rb,
                std::string* error) {
    return recordReadback(gpu, cmd, map.image.image, VK_IMAGE_ASPECT_DEPTH_BIT, map.image.format,
                          map.image.width, map.image.height, map.image.layers,
                          VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, kShadowReaders, 0,
                          kShadowReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, rb, error);
}
} // namespace

bool recordTruthReadbacks(Renderer& r, VkCommandBuffer cmd, TruthReadbacks* rb,
                          std::string* error) {
    Gpu& gpu = *r.gpu;
    tyndall::OutputTextures outputs;
    if (tyndall::getOutputTextures(r.context, &outputs) != tyndall::Status::Ok) {
        if (error) *error = "tyndall::getOutputTextures failed (separate outputs are off?)";
        return false;
    }
    const auto* inScatter = static_cast<const tyndall::vk::Texture*>(outputs.inScatter);
    // Tyndall's composite wrote it; its barrier covered shader reads only, so the copy is ours to
    // synchronize, and it goes back to SHADER_READ_ONLY_OPTIMAL with FRAGMENT_SHADER in the
    // second scope (backend_vulkan.h, "Output textures").
    return recordReadback(gpu, cmd, r.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, r.depth.format,
                          r.settings.width, r.settings.height, 1,
                          VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                              VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                              VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                          0, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, &rb->depth, error) &&
           readShadow(gpu, cmd, r.sun, &rb->sun, error) &&
           readShadow(gpu, cmd, r.lamps[0], &rb->lamps[0], error) &&
           readShadow(gpu, cmd, r.lamps[1], &rb->lamps[1], error) &&
           readShadow(gpu, cmd, r.spot, &rb->spot, error) &&
           recordReadback(
               gpu, cmd, inScatter->image, VK_IMAGE_ASPECT_COLOR_BIT, inScatter->format,
               r.settings.width, r.settings.height, 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, &rb->inScatter, error);
}

bool runTruthCheck(const Renderer& r, const TruthReadbacks& rb, const std::string& outDir,
                   TruthResult* result, std::string* error) {
    const tyndall::image::Image depth = toImage(rb.depth);
    const tyndall::image::Image sunMap = toImage(rb.sun);
    const tyndall::image::Image lampMaps[kLampCount] = {toImage(rb.lamps[0]), toImage(rb.lamps[1])};
    const tyndall::image::Image spotMap = toImage(rb.spot);
    const tyndall::image::Image tyndallInScatter = toImage(rb.inScatter);
    const float depthBias = tyndall::presetVolume(r.settings.quality).depthBias;

    // The same lights renderVolume was given, each with the engine's map as it read it.
    std::vector<tyndall::truth::LightInput> lights;
    auto add = [&](const tyndall::LightDesc& light, const tyndall::image::Image* map,
                   const tyndall::ShadowMapDesc& desc) {
        tyndall::truth::LightInput in;
        in.light = light;
        in.visibility = tyndall::truth::Visibility::ShadowMap;
        in.shadowMap = map;
        in.shadowDesc = desc;
        in.depthBias = depthBias;
        lights.push_back(in);
    };
    add(r.sunDesc, &sunMap, r.sun.desc);
    if (r.lampsOn) {
        for (uint32_t i = 0; i < kLampCount; ++i)
            add(r.lampDescs[i], &lampMaps[i], r.lamps[i].desc);
        add(r.spotDesc, &spotMap, r.spot.desc);
    }
    tyndall::truth::Inputs inputs;
    inputs.viewer = r.viewer;
    inputs.depth = &depth;
    inputs.medium = r.medium;
    inputs.lights = lights.data();
    inputs.lightCount = uint32_t(lights.size());
    tyndall::truth::Options options;
    options.relativeTolerance = 1e-5; // far below the bound checked
    tyndall::truth::Result truth;
    if (!tyndall::truth::integrate(inputs, options, &truth, error)) return false;
    result->truthSeconds = truth.seconds;
    result->maxRelativeErrorBound = truth.maxRelativeErrorBound;

    // Metrics as docs/accuracy.md states the presets' error: SMAPE and the 99th percentile of
    // |x - y| / (|y| + 1e-4).
    tyndall::image::Metrics m;
    if (!tyndall::image::computeMetrics(tyndallInScatter, truth.inScatter, 1e-4, &m, error))
        return false;
    // Shafts: the share of pixels whose in-scattering the shadows cut by a fifth or more, against
    // the same lights unshadowed (a frame without shafts has none).
    for (tyndall::truth::LightInput& l : lights)
        l.visibility = tyndall::truth::Visibility::None;
    tyndall::truth::Result open;
    if (!tyndall::truth::integrate(inputs, options, &open, error)) return false;
    uint64_t shadowed = 0;
    const size_t pixels = size_t(truth.inScatter.width) * truth.inScatter.height;
    for (size_t i = 0; i < pixels; ++i) {
        double lit = 0.0, unshadowed = 0.0;
        for (uint32_t c = 0; c < 3; ++c) {
            lit += truth.inScatter.data[i * 3 + c];
            unshadowed += open.inScatter.data[i * 3 + c];
        }
        if (lit < 0.8 * unshadowed) ++shadowed;
    }
    result->shadowedFraction = pixels ? double(shadowed) / double(pixels) : 0.0;
    result->smape = m.smape;
    result->p99 = m.relErrorP99;
    result->p50 = m.relErrorP50;
    if (!outDir.empty()) {
        const float exposure = tyndall::image::autoExposure(truth.inScatter);
        std::string e;
        tyndall::image::writeExr(outDir + "/truth_inscatter.exr", truth.inScatter,
                                 tyndall::image::ExrPixel::Float, &e);
        tyndall::image::writeExr(outDir + "/tyndall_inscatter.exr", tyndallInScatter,
                                 tyndall::image::ExrPixel::Float, &e);
        tyndall::image::writePngPreview(outDir + "/truth_inscatter.png", truth.inScatter, exposure,
                                        &e);
        tyndall::image::writePngPreview(outDir + "/tyndall_inscatter.png", tyndallInScatter,
                                        exposure, &e);
    }
    return true;
}

void destroyTruthReadbacks(Gpu& gpu, TruthReadbacks* rb) {
    destroyReadback(gpu, &rb->depth);
    destroyReadback(gpu, &rb->sun);
    for (Readback& l : rb->lamps)
        destroyReadback(gpu, &l);
    destroyReadback(gpu, &rb->spot);
    destroyReadback(gpu, &rb->inScatter);
}

} // namespace engine
