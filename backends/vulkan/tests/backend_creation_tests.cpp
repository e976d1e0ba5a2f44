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

TEST_CASE("the context rejects unimplemented resource requests with a clear message",
          "[creation]") {
    test::Gpu gpu;
    test::MessageLog log;
    BackendInterface table;
    REQUIRE(vk::createBackend(gpu.initInfo(), &table) == Status::Ok);
    ContextDesc desc;
    desc.framebufferWidth = 64;
    desc.framebufferHeight = 32;
    desc.msaaSamples = 4;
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
