// An OpenEXR input stream over bytes in memory (readExrFromMemory): the reader sees exactly the
// bytes it was given, so a truncated or hostile buffer fails like a truncated or hostile file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <OpenEXR/ImfIO.h>

namespace tyndall::image {

// Does not own the bytes; they must outlive the stream. Reads past the end throw (as
// Imf::StdIFStream does at end of file), and OpenEXR turns that into its own error.
class ExrMemoryStream : public Imf::IStream {
public:
    ExrMemoryStream(const char* data, size_t size, const std::string& name);

    bool read(char c[], int n) override;
    uint64_t tellg() override;
    void seekg(uint64_t pos) override;

private:
    const char* data_;
    size_t size_;
    size_t position_ = 0;
};

} // namespace tyndall::image
