#include <catch2/catch.hpp>

#include "test_support.h"

using namespace tyndall;

TEST_CASE("createBackend fills a complete table for a capable device", "[creation]") {
    test::Gpu gpu;
    BackendInterface table;
    REQUIRE(vk::createBackend(gpu.initInfo(), &table) == Status::Ok);
    CHECK(table.version == kBackendInterfaceVersion);
    CHECK(table.name != nullptr);
    CHECK(table.userData != nullptr);
    CHECK(table.createResources != nullptr);
    CHECK(table.destroyResources != nullptr);
    CHECK(table.recordPass != nullptr);
    CHECK(table.readTimings != nullptr);
    CHECK(table.abandonFrame != nullptr);
    CHECK(table.getOutputs != nullptr);
    vk::destroyBackend(&table);
    CHECK(table.userData == nullptr);
    gpu.finish();
}

TEST_CASE("createBackend rejects a bad InitInfo and names the field", "[creation]") {
    test::Gpu gpu;
    test::MessageLog log;
    vk::InitInfo info = gpu.initInfo();
    info.messageCallback = test::MessageLog::callback;
    info.messageUserData = &log;
    BackendInterface table;

    info.device = VK_NULL_HANDLE;
    CHECK(vk::createBackend(info, &table) == Status::InvalidArgument);
    CHECK(log.mentions("InitInfo::device"));
    CHECK(table.userData == nullptr);

    info = gpu.initInfo();
    info.messageCallback = test::MessageLog::callback;
    info.messageUserData = &log;
    info.framesInFlight = 0;
    CHECK(vk::createBackend(info, &table) == Status::InvalidArgument);
    CHECK(log.mentions("framesInFlight"));
    gpu.finish();
}

TEST_CASE("createBackend rejects a device without a required feature", "[creation]") {
    vk::headless::DeviceOptions options;
    options.disableDualSrcBlend = true;
    test::Gpu gpu(options);
    test::MessageLog log;
    vk::InitInfo info = gpu.initInfo();
    info.messageCallback = test::MessageLog::callback;
    info.messageUserData = &log;
    BackendInterface table;
    CHECK(vk::createBackend(info, &table) == Status::Unsupported);
    CHECK(log.mentions("dualSrcBlend"));
    CHECK(table.userData == nullptr);
    gpu.finish();
}

TEST_CASE("the context rejects a sample count the device does not support, naming the field",
          "[creation]") {
    test::Gpu gpu;
    // The counts the device renders the accumulation format with (lavapipe: 1 and 4).
    VkImageFormatProperties properties{};
    REQUIRE(vkGetPhysicalDeviceImageFormatProperties(
                gpu.device.physicalDevice, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_TYPE_2D,
                VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0,
                &properties) == VK_SUCCESS);
    const VkSampleCountFlags supported =
        properties.sampleCounts & gpu.device.properties.limits.framebufferColorSampleCounts;
    uint32_t unsupported = 0;
    for (uint32_t n : {2u, 8u})
        if (!(supported & n) && !unsupported) unsupported = n;
    if (!unsupported) {
        WARN("the device supports 2 and 8 samples: nothing to reject");
        gpu.finish();
        return;
    }
    test::MessageLog log;
    BackendInterface table;
    REQUIRE(vk::createBackend(gpu.initInfo(), &table) == Status::Ok);
    ContextDesc desc;
    desc.framebufferWidth = 64;
    desc.framebufferHeight = 32;
    desc.msaaSamples = unsupported;
    desc.backend = table;
    desc.messageCallback = test::MessageLog::callback;
    desc.messageUserData = &log;
    Context* context = nullptr;
    CHECK(createContext(desc, &context) == Status::Unsupported);
    CHECK(context == nullptr);
    CHECK(log.mentions("msaaSamples"));
    vk::destroyBackend(&table);
    gpu.finish();
}
