// Uses the installed package's public API the way an engine would, without a GPU: context
// creation against a stub backend (rejected while incomplete, accepted once complete), the
// presets, and — with the Vulkan component — the backend factory's argument check. Exits 0 when
// every call behaves as its header documents; prints the first difference otherwise.
#include <cstdio>
#include <string>

#include <tyndall/tyndall.h>
#if TYNDALL_CONSUMER_VULKAN
#include <tyndall/vulkan/backend_vulkan.h>
#endif

namespace {

int failures = 0;

void expect(bool condition, const char* what) {
    if (!condition) {
        std::fprintf(stderr, "package consumer: FAILED: %s\n", what);
        ++failures;
    }
}

// The last message a callback received.
void keepMessage(tyndall::Severity, const char* text, void* userData) {
    *static_cast<std::string*>(userData) = text;
}

// A backend that records nothing: enough for createContext / destroyContext.
struct StubBackend {
    int resources = 0;
};
tyndall::Status stubCreateResources(void* userData, const tyndall::BackendResourceDesc&,
                                    void** outResources) {
    ++static_cast<StubBackend*>(userData)->resources;
    *outResources = userData; // any non-null handle
    return tyndall::Status::Ok;
}
void stubDestroyResources(void* userData, void*) {
    --static_cast<StubBackend*>(userData)->resources;
}
tyndall::Status stubRecordPass(void*, void*, tyndall::CommandList, const tyndall::PassDesc&) {
    return tyndall::Status::Ok;
}

void checkCore() {
    expect(tyndall::libraryVersion() == TYNDALL_VERSION, "libraryVersion() == TYNDALL_VERSION");

    const tyndall::VolumeDesc volume = tyndall::presetVolume(tyndall::Quality::High);
    expect(volume.maxMeshResolution >= 1 && volume.maxMeshResolution <= tyndall::kMaxVolumeMeshCells,
           "presetVolume(High).maxMeshResolution in [1, kMaxVolumeMeshCells]");

    std::string message;
    StubBackend stub;
    tyndall::ContextDesc desc = tyndall::presetContext(tyndall::Quality::High, 1280, 720);
    desc.messageCallback = keepMessage;
    desc.messageUserData = &message;
    desc.backend.version = tyndall::kBackendInterfaceVersion;
    desc.backend.name = "stub";
    desc.backend.userData = &stub;
    desc.backend.createResources = stubCreateResources;
    desc.backend.destroyResources = stubDestroyResources;
    // recordPass deliberately left null.
    tyndall::Context* context = nullptr;
    expect(tyndall::createContext(desc, &context) == tyndall::Status::InvalidArgument,
           "createContext without recordPass returns InvalidArgument");
    expect(context == nullptr, "a rejected context is null");
    expect(message.find("ContextDesc.backend.recordPass") != std::string::npos,
           "the message names ContextDesc.backend.recordPass");

    desc.backend.recordPass = stubRecordPass;
    expect(tyndall::createContext(desc, &context) == tyndall::Status::Ok,
           "createContext with a complete stub backend returns Ok");
    expect(context != nullptr && stub.resources == 1, "the context created the backend's resources");
    tyndall::destroyContext(context);
    expect(stub.resources == 0, "destroyContext destroyed the backend's resources");
}

#if TYNDALL_CONSUMER_VULKAN
void checkVulkan() {
    // Through a pointer, so that a missing backend symbol fails the link, not just the call.
    tyndall::Status (*const create)(const tyndall::vk::InitInfo&, tyndall::BackendInterface*) =
        &tyndall::vk::createBackend;
    std::string message;
    tyndall::vk::InitInfo info; // no instance, no device
    info.messageCallback = keepMessage;
    info.messageUserData = &message;
    tyndall::BackendInterface backend;
    expect(create(info, &backend) == tyndall::Status::InvalidArgument,
           "vk::createBackend with an empty InitInfo returns InvalidArgument");
    expect(message.find("InitInfo::instance") != std::string::npos,
           "the message names InitInfo::instance");
    expect(backend.userData == nullptr, "a failed createBackend leaves the table empty");
    tyndall::vk::destroyBackend(&backend); // an empty table is ignored
}
#endif

} // namespace

int main() {
    checkCore();
#if TYNDALL_CONSUMER_VULKAN
    checkVulkan();
    const char* components = "core, vulkan";
#else
    const char* components = "core";
#endif
    if (failures) return 1;
    std::printf("package consumer: Tyndall %u.%u.%u (%s) OK\n", TYNDALL_VERSION_MAJOR,
                TYNDALL_VERSION_MINOR, TYNDALL_VERSION_PATCH, components);
    return 0;
}
