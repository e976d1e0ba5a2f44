// PNG writing with zlib alone: signature, IHDR, sRGB, one IDAT of unfiltered scanlines, IEND.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <zlib.h>

#include "tyndall/image/image.h"

namespace tyndall::image {
namespace {

bool fail(std::string* error, const std::string& path, const std::string& what) {
    if (error) *error = path + ": " + what;
    return false;
}

void appendBigEndian(std::vector<unsigned char>* out, uint32_t value) {
    out->push_back(static_cast<unsigned char>(value >> 24));
    out->push_back(static_cast<unsigned char>(value >> 16));
    out->push_back(static_cast<unsigned char>(value >> 8));
    out->push_back(static_cast<unsigned char>(value));
}

void appendChunk(std::vector<unsigned char>* out, const char type[4],
                 const std::vector<unsigned char>& payload) {
    appendBigEndian(out, uint32_t(payload.size()));
    const size_t typeStart = out->size();
    out->insert(out->end(), type, type + 4);
    out->insert(out->end(), payload.begin(), payload.end());
    // The CRC covers the chunk type and data, not the length.
    const uLong crc =
        crc32(crc32(0L, Z_NULL, 0), out->data() + typeStart, uInt(out->size() - typeStart));
    appendBigEndian(out, uint32_t(crc));
}

// Display-ready 8-bit samples (grey, RGB or RGBA) → PNG bytes on disk.
bool writePngBytes(const std::string& path, uint32_t width, uint32_t height, uint32_t channels,
                   const std::vector<unsigned char>& samples, std::string* error) {
    const unsigned char colourType = channels == 1 ? 0 : channels == 3 ? 2 : 6;
    const size_t rowBytes = size_t(width) * channels;

    std::vector<unsigned char> raw;
    raw.reserve((rowBytes + 1) * height);
    for (uint32_t y = 0; y < height; ++y) {
        raw.push_back(0); // filter type None: previews are small, simplicity wins over size
        raw.insert(raw.end(), samples.begin() + std::ptrdiff_t(y * rowBytes),
                   samples.begin() + std::ptrdiff_t((y + 1) * rowBytes));
    }
    uLongf compressedSize = compressBound(uLong(raw.size()));
    std::vector<unsigned char> compressed(compressedSize);
    if (compress2(compressed.data(), &compressedSize, raw.data(), uLong(raw.size()), 6) != Z_OK)
        return fail(error, path, "zlib compression failed");
    compressed.resize(compressedSize);

    std::vector<unsigned char> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> header;
    appendBigEndian(&header, width);
    appendBigEndian(&header, height);
    header.insert(header.end(),
                  {8, colourType, 0, 0, 0}); // depth, colour, deflate, filter, no interlace
    appendChunk(&file, "IHDR", header);
    appendChunk(&file, "sRGB", {0}); // perceptual rendering intent
    appendChunk(&file, "IDAT", compressed);
    appendChunk(&file, "IEND", {});

    FILE* out = std::fopen(path.c_str(), "wb");
    if (!out) return fail(error, path, "cannot open for writing");
    const bool written = std::fwrite(file.data(), 1, file.size(), out) == file.size();
    const bool closed = std::fclose(out) == 0;
    if (!written || !closed) return fail(error, path, "write failed");
    return true;
}

bool checkImage(const std::string& path, const Image& image, std::string* error) {
    if (image.width == 0 || image.height == 0)
        return fail(error, path, "cannot write an empty image");
    if (image.width > (1u << 24) || image.height > (1u << 24))
        return fail(error, path, "image too large for a PNG preview");
    if (image.channels < 1 || image.channels > 4)
        return fail(error, path, std::to_string(image.channels) + " channels (1 to 4 supported)");
    if (image.data.size() != size_t(image.width) * image.height * image.channels)
        return fail(error, path, "pixel data size does not match width × height × channels");
    return true;
}

unsigned char quantize(float value) {
    // NaN compares false everywhere and becomes 0, so a broken pixel shows black.
    const float clamped = value > 0.0f ? std::min(value, 1.0f) : 0.0f;
    return static_cast<unsigned char>(std::lround(clamped * 255.0f));
}

// Writes `image` as PNG after mapping every sample through `map`. Two-channel images become RGB
// with blue 0, so R and G keep their meaning.
template <class Map>
bool writeMapped(const std::string& path, const Image& image, Map map, bool keepAlpha,
                 std::string* error) {
    if (!checkImage(path, image, error)) return false;
    const uint32_t inChannels = image.channels;
    const uint32_t outChannels = inChannels == 1 ? 1 : (inChannels == 4 && keepAlpha) ? 4 : 3;
    std::vector<unsigned char> samples(size_t(image.width) * image.height * outChannels, 0);
    const size_t pixels = size_t(image.width) * image.height;
    for (size_t p = 0; p < pixels; ++p) {
        const float* in = &image.data[p * inChannels];
        unsigned char* out = &samples[p * outChannels];
        const uint32_t colourChannels = std::min(inChannels, outChannels == 4 ? 3u : outChannels);
        for (uint32_t c = 0; c < colourChannels; ++c)
            out[c] = quantize(map(in[c]));
        if (outChannels == 4) out[3] = quantize(in[3]);
    }
    return writePngBytes(path, image.width, image.height, outChannels, samples, error);
}

} // namespace

// The alpha of an RGBA image is dropped: an HDR image's alpha says nothing about display and a
// transparent preview would hide the radiance.
bool writePngPreview(const std::string& path, const Image& image, float exposure,
                     std::string* error) {
    if (!std::isfinite(exposure) || exposure < 0.0f)
        return fail(error, path, "exposure must be finite and >= 0");
    auto toneMap = [exposure](float value) { return displayValue(value, exposure); };
    return writeMapped(path, image, toneMap, false, error);
}

bool writePng8(const std::string& path, const Image& image, std::string* error) {
    return writeMapped(
        path, image, [](float value) { return value; }, true, error);
}

} // namespace tyndall::image
