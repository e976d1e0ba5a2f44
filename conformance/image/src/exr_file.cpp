// EXR reading and writing through OpenEXR. OpenEXR reports every failure by throwing; nothing may
// escape the public API, so each entry point catches everything and turns it into a message.
#include <algorithm>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include "exr_header.h"
#include "exr_memory_stream.h"
#include "tyndall/image/image.h"

namespace tyndall::image {
namespace {

// More channels than any image the suite writes (4) and a few to spare; every one is decoded.
constexpr uint32_t kMaxFileChannels = 16;

bool fail(std::string* error, const std::string& path, const std::string& what) {
    if (error) *error = path + ": " + what;
    return false;
}

std::vector<std::string> channelNames(uint32_t channels) {
    switch (channels) {
    case 1:
        return {"Y"};
    case 2:
        return {"R", "G"};
    case 3:
        return {"R", "G", "B"};
    case 4:
        return {"R", "G", "B", "A"};
    default:
        return {};
    }
}

bool writeExrOrThrow(const std::string& path, const Image& image, ExrPixel pixel) {
    const std::vector<std::string> names = channelNames(image.channels);
    const int width = int(image.width), height = int(image.height);
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    const Imf::PixelType type = pixel == ExrPixel::Half ? Imf::HALF : Imf::FLOAT;
    for (const std::string& name : names)
        header.channels().insert(name, Imf::Channel(type));

    // Half pixels are converted here rather than by OpenEXR so the rounding (to nearest, as
    // Imath::half does) does not depend on the library's frame-buffer conversion path.
    std::vector<Imath::half> halves;
    Imf::FrameBuffer frameBuffer;
    const size_t channels = image.channels;
    if (pixel == ExrPixel::Half) {
        halves.resize(image.data.size());
        for (size_t i = 0; i < halves.size(); ++i)
            halves[i] = Imath::half(image.data[i]);
        for (size_t c = 0; c < channels; ++c)
            frameBuffer.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(&halves[c]),
                                                    sizeof(Imath::half) * channels,
                                                    sizeof(Imath::half) * channels * image.width));
    } else {
        // OpenEXR only reads through the slice pointers when writing; the cast drops const.
        char* base = const_cast<char*>(reinterpret_cast<const char*>(image.data.data()));
        for (size_t c = 0; c < channels; ++c)
            frameBuffer.insert(names[c], Imf::Slice(Imf::FLOAT, base + sizeof(float) * c,
                                                    sizeof(float) * channels,
                                                    sizeof(float) * channels * image.width));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(height);
    return true;
}

std::string sizeText(int64_t width, int64_t height) {
    return std::to_string(width) + " x " + std::to_string(height);
}

// Where an EXR's bytes come from: the file `name`, or `size` bytes at `data` (then `name` only
// names them in messages).
struct ExrSource {
    const std::string& name;
    const char* data = nullptr;
    size_t size = 0;
    bool inMemory() const { return data != nullptr; }
    // Our own bounded read of the header (a file is opened anew each time, so a file changed
    // between two reads is caught).
    bool headerFacts(detail::ExrHeaderFacts* facts, std::string* what) const {
        if (!inMemory()) return detail::readExrHeaderFacts(name, facts, what);
        std::istringstream in(std::string(data, std::min(size, detail::kMaxExrHeaderBytes + 8)));
        return detail::readExrHeaderFacts(in, facts, what);
    }
};

// The header against the limits, before OpenEXR opens the file.
bool checkHeader(const ExrSource& source, const ExrLimits& limits, std::string* error) {
    const std::string& path = source.name;
    detail::ExrHeaderFacts facts;
    std::string what;
    if (!source.headerFacts(&facts, &what)) return fail(error, path, what);
    if (facts.multiPartOrDeep) return fail(error, path, "multi-part and deep files are not read");
    if (facts.tiled) return fail(error, path, "tiled files are not read (scan lines only)");
    if (facts.subsampled) return fail(error, path, "subsampled channels are not read");
    if (facts.channels < 1 || facts.channels > kMaxFileChannels)
        return fail(error, path,
                    std::to_string(facts.channels) + " channels in the file (1 to " +
                        std::to_string(kMaxFileChannels) + " are read)");
    const int64_t w = facts.width, h = facts.height;
    if (w <= 0 || h <= 0) return fail(error, path, "empty data window (" + sizeText(w, h) + ")");
    if (limits.width != 0 && (w != limits.width || h != limits.height))
        return fail(error, path,
                    "data window " + sizeText(w, h) + ", expected " +
                        sizeText(limits.width, limits.height));
    if (w > limits.maxWidth || h > limits.maxHeight)
        return fail(error, path,
                    "data window " + sizeText(w, h) + " exceeds the limit of " +
                        sizeText(limits.maxWidth, limits.maxHeight));
    // OpenEXR decodes every channel of the file, read or not: the samples counted are the
    // file's.
    if (uint64_t(w) * uint64_t(h) * facts.channels > limits.maxSamples)
        return fail(error, path,
                    "data window " + sizeText(w, h) + " with " + std::to_string(facts.channels) +
                        " channel(s) has more than the " + std::to_string(limits.maxSamples) +
                        " samples a read may allocate");
    return true;
}

bool readExrOrThrow(const ExrSource& source, Image* image, const ExrLimits& limits,
                    std::string* error) {
    const std::string& path = source.name;
    if (!checkHeader(source, limits, error)) return false;
    std::unique_ptr<ExrMemoryStream> stream;
    std::unique_ptr<Imf::InputFile> opened;
    if (source.inMemory()) {
        stream = std::make_unique<ExrMemoryStream>(source.data, source.size, path);
        opened = std::make_unique<Imf::InputFile>(*stream);
    } else {
        opened = std::make_unique<Imf::InputFile>(path.c_str());
    }
    Imf::InputFile& file = *opened;
    const Imf::Header& header = file.header();
    const Imf::ChannelList& list = header.channels();
    auto has = [&](const char* name) { return list.findChannel(name) != nullptr; };

    std::vector<std::string> names;
    if (has("Y"))
        names = {"Y"};
    else if (has("R") && has("G") && has("B") && has("A"))
        names = {"R", "G", "B", "A"};
    else if (has("R") && has("G") && has("B"))
        names = {"R", "G", "B"};
    else if (has("R") && has("G"))
        names = {"R", "G"};
    else
        return fail(error, path, "no Y, RGB, RGBA or RG channels");

    // OpenEXR's reading of the header must agree with ours: the limits were checked on ours.
    const Imath::Box2i window = header.dataWindow();
    const int64_t width = int64_t(window.max.x) - window.min.x + 1;
    const int64_t height = int64_t(window.max.y) - window.min.y + 1;
    detail::ExrHeaderFacts facts;
    std::string what;
    if (!source.headerFacts(&facts, &what) || facts.width != width ||
        facts.height != height)
        return fail(error, path, "the data window changed while the file was read");
    if (limits.channels != 0 && names.size() != limits.channels)
        return fail(error, path,
                    std::to_string(names.size()) + " channel(s), expected " +
                        std::to_string(limits.channels));
    if (uint64_t(width) * uint64_t(height) * names.size() > limits.maxSamples)
        return fail(error, path,
                    "data window " + sizeText(width, height) + " with " +
                        std::to_string(names.size()) + " channels has more than the " +
                        std::to_string(limits.maxSamples) + " samples a read may allocate");

    Image result(uint32_t(width), uint32_t(height), uint32_t(names.size()));
    const size_t xStride = sizeof(float) * result.channels;
    const size_t yStride = xStride * result.width;
    Imf::FrameBuffer frameBuffer;
    for (size_t c = 0; c < names.size(); ++c)
        frameBuffer.insert(names[c],
                           Imf::Slice::Make(Imf::FLOAT, &result.data[c], window, xStride, yStride));
    file.setFrameBuffer(frameBuffer);
    file.readPixels(window.min.y, window.max.y);
    *image = std::move(result);
    return true;
}

} // namespace

bool writeExr(const std::string& path, const Image& image, ExrPixel pixel, std::string* error) {
    if (image.width == 0 || image.height == 0)
        return fail(error, path, "cannot write an empty image");
    if (channelNames(image.channels).empty())
        return fail(error, path,
                    "cannot write " + std::to_string(image.channels) +
                        " channels (1 to 4 supported)");
    if (image.data.size() != size_t(image.width) * image.height * image.channels)
        return fail(error, path, "pixel data size does not match width × height × channels");
    try {
        return writeExrOrThrow(path, image, pixel);
    } catch (const std::exception& e) {
        return fail(error, path, e.what());
    } catch (...) {
        return fail(error, path, "unknown error writing EXR");
    }
}

ExrLimits expectedExr(uint32_t width, uint32_t height, uint32_t channels) {
    ExrLimits limits;
    limits.width = width;
    limits.height = height;
    limits.channels = channels;
    return limits;
}

bool readExr(const std::string& path, Image* image, std::string* error) {
    return readExr(path, image, ExrLimits{}, error);
}

bool readExr(const std::string& path, Image* image, const ExrLimits& limits, std::string* error) {
    if (!image) return fail(error, path, "no output image given");
    try {
        return readExrOrThrow(ExrSource{path}, image, limits, error);
    } catch (const std::exception& e) {
        return fail(error, path, e.what());
    } catch (...) {
        return fail(error, path, "unknown error reading EXR");
    }
}

bool readExrFromMemory(const void* data, size_t size, const std::string& name, Image* image,
                       std::string* error) {
    return readExrFromMemory(data, size, name, image, ExrLimits{}, error);
}

bool readExrFromMemory(const void* data, size_t size, const std::string& name, Image* image,
                       const ExrLimits& limits, std::string* error) {
    if (!image) return fail(error, name, "no output image given");
    if (!data && size > 0) return fail(error, name, "no data given");
    static const char kEmpty = 0;
    try {
        return readExrOrThrow(ExrSource{name, data ? static_cast<const char*>(data) : &kEmpty, size},
                              image, limits, error);
    } catch (const std::exception& e) {
        return fail(error, name, e.what());
    } catch (...) {
        return fail(error, name, "unknown error reading EXR");
    }
}

} // namespace tyndall::image
