#include "tyndall/status.h"
#include "tyndall/version.h"

namespace tyndall {

const char* toString(Status status) {
    switch (status) {
    case Status::Ok: return "Ok";
    case Status::InvalidArgument: return "InvalidArgument";
    case Status::InvalidState: return "InvalidState";
    case Status::OutOfMemory: return "OutOfMemory";
    case Status::Unsupported: return "Unsupported";
    case Status::VersionMismatch: return "VersionMismatch";
    case Status::BackendError: return "BackendError";
    case Status::IoError: return "IoError";
    }
    return "Unknown";
}

uint32_t libraryVersion() { return TYNDALL_VERSION; }

} // namespace tyndall
