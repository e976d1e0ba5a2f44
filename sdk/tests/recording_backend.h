// A backend that records what the core asks of it: lets the core's planning be tested without a
// GPU.
#pragma once

#include <string>
#include <vector>

#include "tyndall/context.h"
#include "tyndall/presets.h"

namespace tyndall::testing {

struct RecordedPass {
    PassDesc pass;
    GpuViewConstants view{};
    GpuLightConstants light{};
    bool hasLight = false;
};

struct RecordingBackend {
    BackendResourceDesc resources;
    bool created = false, destroyed = false;
    Status createStatus = Status::Ok;
    std::vector<RecordedPass> passes;
    uint32_t abandonedFrames = 0;
    // recordPass fails (BackendError) for the pass of this kind, once; then records normally.
    bool failNext = false;
    PassKind failKind = PassKind::ShadowVolumeMesh;
    // The output textures getOutputs hands out (stand-ins: only their addresses matter).
    int inScatter = 0, transmittance = 0;

    BackendInterface table() {
        BackendInterface b;
        b.version = kBackendInterfaceVersion;
        b.name = "recording";
        b.userData = this;
        b.createResources = [](void* user, const BackendResourceDesc& desc, void** out) {
            auto* self = static_cast<RecordingBackend*>(user);
            self->resources = desc;
            self->created = true;
            *out = self->createStatus == Status::Ok ? self : nullptr;
            return self->createStatus;
        };
        b.destroyResources = [](void* user, void*) {
            static_cast<RecordingBackend*>(user)->destroyed = true;
        };
        b.abandonFrame = [](void* user, void*) {
            ++static_cast<RecordingBackend*>(user)->abandonedFrames;
        };
        b.getOutputs = [](void* user, void*, TextureHandle* outInScatter,
                          TextureHandle* outTransmittance) {
            auto* self = static_cast<RecordingBackend*>(user);
            *outInScatter = &self->inScatter;
            *outTransmittance = &self->transmittance;
            return Status::Ok;
        };
        b.recordPass = [](void* user, void*, CommandList, const PassDesc& pass) {
            auto* self = static_cast<RecordingBackend*>(user);
            if (self->failNext && pass.kind == self->failKind) {
                self->failNext = false;
                return Status::BackendError;
            }
            RecordedPass r;
            r.pass = pass;
            if (pass.view) r.view = *pass.view;
            if (pass.light) r.light = *pass.light, r.hasLight = true;
            // Pointers are only valid during the call: keep copies, never the pointers.
            r.pass.view = nullptr, r.pass.light = nullptr, r.pass.composite = nullptr;
            self->passes.push_back(r);
            return Status::Ok;
        };
        return b;
    }
};

struct MessageLog {
    std::vector<std::string> errors;
    static void callback(Severity severity, const char* text, void* user) {
        if (severity == Severity::Error) static_cast<MessageLog*>(user)->errors.emplace_back(text);
    }
    bool mentions(const std::string& needle) const {
        for (const auto& e : errors)
            if (e.find(needle) != std::string::npos) return true;
        return false;
    }
};

// A context on a recording backend whose messages go to `log`; destroyed with the object.
struct RecordedContext {
    RecordingBackend backend;
    MessageLog log;
    Context* context = nullptr;
    Status status = Status::Ok;

    explicit RecordedContext(Quality quality = Quality::High, uint32_t width = 64, uint32_t height = 32) {
        ContextDesc desc = presetContext(quality, width, height);
        desc.backend = backend.table();
        desc.messageCallback = &MessageLog::callback;
        desc.messageUserData = &log;
        status = createContext(desc, &context);
    }
    ~RecordedContext() { destroyContext(context); }
    RecordedContext(const RecordedContext&) = delete;
    RecordedContext& operator=(const RecordedContext&) = delete;
};

} // namespace tyndall::testing
