// Status codes and the message callback. No Tyndall call throws: each fallible call returns a
// Status, and the details (which field, which value, why) go to the context's message callback.
#pragma once

#include <cstdint>

namespace tyndall {

enum class Status : int32_t {
    Ok = 0,
    InvalidArgument,  // a descriptor field is out of range; the message names the field
    InvalidState,     // call out of order (e.g. renderVolume outside begin/endAccumulation)
    OutOfMemory,      // a host or device allocation failed
    Unsupported,      // a valid request this backend or device cannot execute
    VersionMismatch,  // header / library / backend versions disagree
    BackendError,     // the backend failed; its message says why
    IoError,          // a file could not be read or written (tools and conformance only)
};

const char* toString(Status status);

enum class Severity : uint32_t { Debug, Info, Warning, Error };

// Called synchronously from the thread that made the failing call. `text` is valid only for the
// duration of the call. May be null in ContextDesc: then messages are dropped.
using MessageCallback = void (*)(Severity severity, const char* text, void* userData);

} // namespace tyndall
