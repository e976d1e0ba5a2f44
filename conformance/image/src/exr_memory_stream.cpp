#include "exr_memory_stream.h"

#include <cstring>

#include <OpenEXR/Iex.h>

namespace tyndall::image {

ExrMemoryStream::ExrMemoryStream(const char* data, size_t size, const std::string& name)
    : Imf::IStream(name.c_str()), data_(data), size_(size) {}

// IStream's contract: read n bytes or throw; return whether bytes remain after them.
bool ExrMemoryStream::read(char c[], int n) {
    if (n < 0 || position_ > size_ || size_t(n) > size_ - position_)
        throw IEX_NAMESPACE::InputExc("unexpected end of file");
    std::memcpy(c, data_ + position_, size_t(n));
    position_ += size_t(n);
    return position_ < size_;
}

uint64_t ExrMemoryStream::tellg() { return position_; }

// A position past the end is kept: the next read then fails, as with a file.
void ExrMemoryStream::seekg(uint64_t pos) {
    position_ = pos > uint64_t(SIZE_MAX) ? SIZE_MAX : size_t(pos);
}

} // namespace tyndall::image
