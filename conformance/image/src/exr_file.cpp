// EXR reading and writing through OpenEXR. OpenEXR reports every failure by throwing; nothing may
// escape the public API, so each entry point catches everything and turns it into a message.
#include <exception>
#include <string>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include "exr_memory_stream.h"
#include "tyndall/image/image.h"

namespace tyndall::image {
namespace {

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

// `file` is open on the EXR named `path` (a file, or bytes in memory).
bool readExrOrThrow(Imf::InputFile& file, const std::string& path, Image* image,
                    std::string* error) {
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

    const Imath::Box2i window = header.dataWindow();
    const int64_t width = int64_t(window.max.x) - window.min.x + 1;
    const int64_t height = int64_t(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0) return fail(error, path, "empty data window");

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

bool readExr(const std::string& path, Image* image, std::string* error) {
    if (!image) return fail(error, path, "no output image given");
    try {
        Imf::InputFile file(path.c_str());
        return readExrOrThrow(file, path, image, error);
    } catch (const std::exception& e) {
        return fail(error, path, e.what());
    } catch (...) {
        return fail(error, path, "unknown error reading EXR");
    }
}

bool readExrFromMemory(const void* data, size_t size, const std::string& name, Image* image,
                       std::string* error) {
    if (!image) return fail(error, name, "no output image given");
    if (!data && size > 0) return fail(error, name, "no data given");
    try {
        ExrMemoryStream stream(static_cast<const char*>(data), size, name);
        Imf::InputFile file(stream);
        return readExrOrThrow(file, name, image, error);
    } catch (const std::exception& e) {
        return fail(error, name, e.what());
    } catch (...) {
        return fail(error, name, "unknown error reading EXR");
    }
}

} // namespace tyndall::image
