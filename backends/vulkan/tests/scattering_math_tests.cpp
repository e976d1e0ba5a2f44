// The shaders' scattering math against closed forms in double precision.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "phase_probe_comp.h"
#include "test_support.h"

using namespace tyndall;

namespace {

// scattering.glsl's phaseFunction on given inputs: tests/shaders/phase_probe.comp, one invocation
// per probe, through a host-visible storage buffer on the headless device.
struct PhaseProbe {
    float propagation[3];
    PhaseFunction function;
    float towardEye[3];
    float g;
};

std::vector<float> runPhaseProbes(test::Gpu& gpu, const std::vector<PhaseProbe>& probes) {
    VkDevice device = gpu.device.device;
    const VkDeviceSize size = VkDeviceSize(probes.size()) * 12 * sizeof(float);
    VkBufferCreateInfo bufferInfo{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bufferInfo.size = size;
    bufferInfo.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    REQUIRE(vkCreateBuffer(device, &bufferInfo, nullptr, &buffer) == VK_SUCCESS);
    VkMemoryRequirements needs;
    vkGetBufferMemoryRequirements(device, buffer, &needs);
    VkPhysicalDeviceMemoryProperties memory;
    vkGetPhysicalDeviceMemoryProperties(gpu.device.physicalDevice, &memory);
    const VkMemoryPropertyFlags hostVisible =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    VkMemoryAllocateInfo allocation{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocation.allocationSize = needs.size;
    allocation.memoryTypeIndex = memory.memoryTypeCount;
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((needs.memoryTypeBits & (1u << i)) &&
            (memory.memoryTypes[i].propertyFlags & hostVisible) == hostVisible) {
            allocation.memoryTypeIndex = i;
            break;
        }
    REQUIRE(allocation.memoryTypeIndex < memory.memoryTypeCount);
    VkDeviceMemory bufferMemory = VK_NULL_HANDLE;
    REQUIRE(vkAllocateMemory(device, &allocation, nullptr, &bufferMemory) == VK_SUCCESS);
    REQUIRE(vkBindBufferMemory(device, buffer, bufferMemory, 0) == VK_SUCCESS);
    void* mapped = nullptr;
    REQUIRE(vkMapMemory(device, bufferMemory, 0, size, 0, &mapped) == VK_SUCCESS);
    std::vector<float> data(probes.size() * 12, 0.0f);
    for (size_t i = 0; i < probes.size(); ++i) {
        float* p = &data[i * 12];
        std::memcpy(p, probes[i].propagation, sizeof probes[i].propagation);
        p[3] = float(probes[i].function);
        std::memcpy(p + 4, probes[i].towardEye, sizeof probes[i].towardEye);
        p[7] = probes[i].g;
    }
    std::memcpy(mapped, data.data(), size);

    VkDescriptorSetLayoutBinding binding{};
    binding.binding = 1;
    binding.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    binding.descriptorCount = 1;
    binding.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    VkDescriptorSetLayoutCreateInfo setLayoutInfo{
        VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setLayoutInfo.bindingCount = 1;
    setLayoutInfo.pBindings = &binding;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    REQUIRE(vkCreateDescriptorSetLayout(device, &setLayoutInfo, nullptr, &setLayout) == VK_SUCCESS);
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(uint32_t)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    REQUIRE(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout) == VK_SUCCESS);
    VkPipeline pipeline = VK_NULL_HANDLE;
    std::string error;
    INFO(error);
    REQUIRE(vk::headless::createComputePipeline(gpu.device, phase_probe_comp,
                                                sizeof phase_probe_comp, layout, &pipeline,
                                                &error));
    VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    REQUIRE(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool) == VK_SUCCESS);
    VkDescriptorSetAllocateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    setInfo.descriptorPool = pool;
    setInfo.descriptorSetCount = 1;
    setInfo.pSetLayouts = &setLayout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    REQUIRE(vkAllocateDescriptorSets(device, &setInfo, &set) == VK_SUCCESS);
    VkDescriptorBufferInfo bufferRange{buffer, 0, size};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = 1;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    write.pBufferInfo = &bufferRange;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);

    const uint32_t count = uint32_t(probes.size());
    const bool submitted = gpu.device.submitAndWait(
        [&](VkCommandBuffer cmd) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0,
                                    nullptr);
            vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof count, &count);
            vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
            VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            toHost.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
            toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                 VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0,
                                 nullptr);
        },
        &error);
    INFO(error);
    CHECK(submitted);
    std::memcpy(data.data(), mapped, size);
    std::vector<float> results(probes.size());
    for (size_t i = 0; i < probes.size(); ++i) results[i] = data[i * 12 + 8];

    vkDestroyDescriptorPool(device, pool, nullptr);
    vkDestroyPipeline(device, pipeline, nullptr);
    vkDestroyPipelineLayout(device, layout, nullptr);
    vkDestroyDescriptorSetLayout(device, setLayout, nullptr);
    vkUnmapMemory(device, bufferMemory);
    vkDestroyBuffer(device, buffer, nullptr);
    vkFreeMemory(device, bufferMemory, nullptr);
    return results;
}

// Henyey-Greenstein for the exact angle between two given (float) vectors, in long double: the
// half-angle forms are exact in any precision, and long double's 64-bit significand leaves the
// reference ~2^-40 relative below the fp32 bound it is held to.
long double henyeyGreensteinReference(const float (&a)[3], const float (&b)[3], float gf) {
    long double la = 0.0L, lb = 0.0L;
    for (int i = 0; i < 3; ++i) la += (long double)a[i] * a[i], lb += (long double)b[i] * b[i];
    la = std::sqrt(la), lb = std::sqrt(lb);
    long double difference = 0.0L, sum = 0.0L;
    for (int i = 0; i < 3; ++i) {
        const long double u = a[i] / la, v = b[i] / lb;
        difference += (u - v) * (u - v);
        sum += (u + v) * (u + v);
    }
    const long double g = gf, oneMinusCos = difference / 2, onePlusCos = sum / 2;
    const long double denom = g >= 0 ? (1 - g) * (1 - g) + 2 * g * oneMinusCos
                                     : (1 + g) * (1 + g) - 2 * g * onePlusCos;
    const long double pi = 3.141592653589793238462643383279502884L;
    return (1 - g) * (1 + g) / (4 * pi * denom * std::sqrt(denom));
}

} // namespace

TEST_CASE("F stays exact as the extinction goes to zero", "[math]") {
    constexpr uint32_t w = 24, h = 16;
    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, w, h);
        test::Frame f;
        f.viewer = test::makeViewer({0, 0, 0}, {0, 0, -1}, 60.0, w, h, 1.0, 100.0);
        f.depth = test::planeDepth(f.viewer, {0, 0, 1}, -20.0);
        f.light.intensity = {1.0f, 2.0f, 3.0f};
        f.light.directional.direction = {0.0f, -0.5f, -1.0f};
        f.medium.phaseTermCount = 1;
        f.medium.phaseTerms[0].function = PhaseFunction::MieHazy;
        // σt d from 2e-8 to about 20: both branches of the stable (1 - e^{-x}) / σt and the switch
        // between them (x = 0.125 falls inside the 20-23 m of the 6.25e-3 case).
        for (double sigma : {1e-9, 1e-6, 1e-4, 1e-3, 6.25e-3, 1e-2, 0.1, 1.0}) {
            f.medium.phaseTerms[0].density = {float(sigma), float(sigma * 0.5),
                                              float(sigma * 0.25)};
            f.medium.absorption = {float(sigma * 0.1), 0.0f, 0.0f};
            const image::Image L = renderer.render(f, image::Image(w, h, 3, 0.0f));
            double worst = 0.0;
            for (uint32_t y = 0; y < h; ++y)
                for (uint32_t x = 0; x < w; ++x) {
                    const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
                    const glm::dvec3 expected =
                        test::directionalF(f.medium, f.light, ray.direction, ray.distance);
                    for (int c = 0; c < 3; ++c)
                        worst = std::max(worst, std::abs(L.at(x, y, uint32_t(c)) - expected[c]) /
                                                    expected[c]);
                }
            INFO("sigma_s = " << sigma << ": largest relative error " << worst);
            CHECK(worst < 2e-5);
        }
    }
    gpu.finish();
}

TEST_CASE("every phase function matches the core's", "[math]") {
    constexpr uint32_t w = 24, h = 16;
    test::Gpu gpu;
    {
        test::Renderer renderer(gpu, w, h);
        test::Frame f;
        // Looking toward the light and away from it covers cos θ from about -1 to 1 across frames.
        f.depth = image::Image(w, h, 1, 0.9f);
        f.light.intensity = {1.0f, 1.0f, 1.0f};
        f.light.directional.direction = {0.0f, 0.0f, -1.0f};
        f.medium.phaseTermCount = 1;
        for (PhaseFunction p :
             {PhaseFunction::Isotropic, PhaseFunction::Rayleigh, PhaseFunction::HenyeyGreenstein,
              PhaseFunction::MieHazy, PhaseFunction::MieMurky})
            for (double z : {-1.0, 1.0}) {
                f.viewer = test::makeViewer({0, 0, 0}, {0, 0, z}, 90.0, w, h, 1.0, 100.0);
                f.medium.phaseTerms[0].function = p;
                f.medium.phaseTerms[0].density = {0.01f, 0.02f, 0.03f};
                f.medium.phaseTerms[0].eccentricity = 0.7f;
                const image::Image L = renderer.render(f, image::Image(w, h, 3, 0.0f));
                double worst = 0.0;
                for (uint32_t y = 0; y < h; ++y)
                    for (uint32_t x = 0; x < w; ++x) {
                        const test::Ray ray = test::pixelRay(f.viewer, f.depth, x, y);
                        const glm::dvec3 expected =
                            test::directionalF(f.medium, f.light, ray.direction, ray.distance);
                        for (int c = 0; c < 3; ++c)
                            worst =
                                std::max(worst, std::abs(L.at(x, y, uint32_t(c)) - expected[c]) /
                                                    expected[c]);
                    }
                INFO("phase function " << int(p) << ", looking along z = " << z << ": " << worst);
                CHECK(worst < 1e-4);
            }
    }
    gpu.finish();
}

TEST_CASE("Henyey-Greenstein keeps fp32 precision up to |g| = 0.999", "[math]") {
    // Bound, in u = 2^-24 (fp32 rounding; the Vulkan precisions: +, -, * correctly rounded, x/y
    // 2.5 ULP, sqrt inherited from 1/inversesqrt: 2 + 2.5 ULP; 1 ULP <= 2u relative):
    //   1 - cos = |a - b|^2 / 2: a difference, squares, a sum: 5u; the inputs' lengths, 1 ± 2u
    //     each (unit vectors rounded to float), scale it by 4u and add (2u)^2 / 2 absolute,
    //     below u of the (1 - g)^2 >= 1e-6 it is added to: 10u
    //   (1 - g)^2: 1 - g exact (Sterbenz, g >= 0.5) or one rounding, the square one more: 3u;
    //     2g (1 - cos): 11u; their sum (both >= 0): 12u
    //   D sqrt(D): sqrt 9u + D's 12u / 2, the product 12u + 15u + u: 28u
    //   (1 - g)(1 + g) / (4 pi): 5u; the quotient 5u more: 38u in all, rounded up to 64u.
    // Measured on lavapipe: at most 2.5e-7 (4u) over these probes. The former
    // 1 + g^2 - 2g cos(theta), cancelling toward (1 - |g|)^2 at the peak, measured 1.6e-5 at
    // |g| = 0.9, 2.0e-3 at 0.99 and 0.23 at 0.999 on the same probes.
    const double bound = 64.0 / 16777216.0;
    test::Gpu gpu;
    const glm::dvec3 l = glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
    const glm::dvec3 k = glm::normalize(glm::cross(l, glm::dvec3(0.0, 0.0, 1.0)));
    const double pi = 3.14159265358979323846;
    const double thetas[] = {0.0,   1e-6, 1e-5, 1e-4, 3e-4,      1e-3,      3e-3,     0.01,
                             0.03,  0.1,  0.3,  1.0,  2.0,       3.0,       pi - 1e-3, pi - 1e-5,
                             pi};
    const float gs[] = {0.0f, 0.5f, -0.5f, 0.9f, -0.9f, 0.99f, -0.99f, 0.999f, -0.999f};
    std::vector<PhaseProbe> probes;
    for (float g : gs)
        for (double theta : thetas) {
            // Toward the eye at angle theta from the propagation direction, both rounded to float
            // as the shaders receive them.
            const glm::dvec3 e = std::cos(theta) * l + std::sin(theta) * k;
            PhaseProbe p{};
            for (int i = 0; i < 3; ++i)
                p.propagation[i] = float(l[i]), p.towardEye[i] = float(e[i]);
            p.function = PhaseFunction::HenyeyGreenstein;
            p.g = g;
            probes.push_back(p);
        }
    const std::vector<float> got = runPhaseProbes(gpu, probes);
    double worst = 0.0;
    for (size_t i = 0; i < probes.size(); ++i) {
        const PhaseProbe& p = probes[i];
        const double expected = double(henyeyGreensteinReference(p.propagation, p.towardEye, p.g));
        const double error = std::abs(double(got[i]) - expected) / expected;
        worst = std::max(worst, error);
        INFO("g = " << p.g << ", theta = " << thetas[i % std::size(thetas)] << ": p = " << got[i]
                    << ", reference " << expected << ", relative error " << error);
        CHECK(error <= bound);
    }
    INFO("largest relative error " << worst << " (bound " << bound << ")");
    CHECK(worst <= bound);
    gpu.finish();
}
