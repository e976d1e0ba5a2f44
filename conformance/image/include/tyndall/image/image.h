// Float images and their files: EXR (OpenEXR, ZIP-compressed half or float) and PNG previews.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tyndall::image {

// Row-major, top row first, `channels` interleaved floats per pixel.
struct Image {
    uint32_t width = 0, height = 0, channels = 0;
    std::vector<float> data;

    Image() = default;
    Image(uint32_t w, uint32_t h, uint32_t c, float fill = 0.0f)
        : width(w), height(h), channels(c), data(size_t(w) * h * c, fill) {}
    float& at(uint32_t x, uint32_t y, uint32_t c = 0) {
        return data[(size_t(y) * width + x) * channels + c];
    }
    float at(uint32_t x, uint32_t y, uint32_t c = 0) const {
        return data[(size_t(y) * width + x) * channels + c];
    }
};

enum class ExrPixel { Half, Float };

// Channels are named Y (1), RGB (3) or RGBA (4); 2-channel images are written as "R","G".
// Returns false and sets *error (naming the file) on failure. Never throws.
bool writeExr(const std::string& path, const Image& image, ExrPixel pixel, std::string* error);
// What a read may cost, checked against the file's header before any pixel memory is allocated
// (and before OpenEXR, which sizes tables from the header, opens the file): a file is data, and a
// 55 KB file can claim a 65535 × 65535 data window.
struct ExrLimits {
    uint32_t maxWidth = 65536, maxHeight = 65536; // data window sides
    // Pixels × the file's channels (each is decoded, read or not): 2^27 (512 MiB as floats).
    uint64_t maxSamples = uint64_t(1) << 27;
    // The size the caller expects, when it knows it (0: any within the limits above); a file of
    // another size, or (channels != 0) with other channels, is refused before its pixels are read.
    uint32_t width = 0, height = 0, channels = 0;
};
// The limits of an image the caller knows the size of: exactly that size and channel count.
ExrLimits expectedExr(uint32_t width, uint32_t height, uint32_t channels);

// Reads Y, RGB or RGBA channels (whichever the file has, in that preference) as float. Reads
// single-part scan-line files with at most 16 channels, none subsampled (what writeExr writes);
// refuses any file past `limits`, naming the data window and the limit.
bool readExr(const std::string& path, Image* image, const ExrLimits& limits, std::string* error);
// readExr with the default ExrLimits.
bool readExr(const std::string& path, Image* image, std::string* error);
// readExr of an EXR file's bytes already in memory (`size` bytes at `data`, not copied, read only
// during the call); `name` stands for the path in messages. Same channels, checks and errors.
bool readExrFromMemory(const void* data, size_t size, const std::string& name, Image* image,
                       std::string* error);
// The same with `limits` (checked on the header before anything is allocated, as readExr does).
bool readExrFromMemory(const void* data, size_t size, const std::string& name, Image* image,
                       const ExrLimits& limits, std::string* error);

// 8-bit sRGB PNG of an HDR image: x · exposure, then the tone curve x / (1 + x) per channel, then
// the sRGB transfer. 1-channel images are written grey, 2-channel ones as RGB with blue 0, and an
// RGBA image's alpha is dropped (a transparent preview would hide the radiance). NaN shows black.
bool writePngPreview(const std::string& path, const Image& image, float exposure,
                     std::string* error);
// The preview's mapping of one linear sample to the display, before 8-bit quantization: the
// sRGB encoding of t / (1 + t), t = max(value · exposure, 0), in [0, 1]; NaN gives 0 and +Inf 1.
// writePngPreview writes round(255 · displayValue); the temporal stability measures change in it.
float displayValue(float value, float exposure);
// An exposure for writePngPreview that maps the image's log-average luminance (Rec. 709 weights,
// finite pixels only) to 0.5 before the tone curve, i.e. a mid-grey key. 1 for an empty or black
// image. Use one exposure for images that are to be compared side by side.
float autoExposure(const Image& image);
// 8-bit PNG of already display-ready values in [0, 1] (clamped), no tone mapping, sRGB as given.
// Grey, RGB (2 channels: blue 0) or RGBA.
bool writePng8(const std::string& path, const Image& image, std::string* error);

} // namespace tyndall::image
