// The few facts of an EXR file's header that decide what reading it costs, read with bounded
// reads of our own before OpenEXR sees the file: OpenEXR sizes its line-offset table from the
// data window when it opens a file, so a 55 KB file claiming 2^31 lines would cost gigabytes
// before any check of ours could run.
#pragma once

#include <cstdint>
#include <istream>
#include <string>

namespace tyndall::image::detail {

struct ExrHeaderFacts {
    int64_t width = 0, height = 0; // of the data window (max - min + 1; may be <= 0 in a bad file)
    bool multiPartOrDeep = false;  // a layout readExr does not read
    bool tiled = false;            // tiles: OpenEXR allocates a tile buffer the header sizes
    // The channel list: OpenEXR decodes every channel of a line, read or not.
    uint32_t channels = 0;
    bool subsampled = false; // a channel with x or y sampling other than 1
};

// Reads the magic number, the version flags and the attributes up to the end of the header (at
// most kMaxExrHeaderBytes), and takes dataWindow and the channel list from them. False with *what set (no path) when
// the file is not an EXR, is cut short, or has no data window.
constexpr size_t kMaxExrHeaderBytes = size_t(1) << 20;
bool readExrHeaderFacts(const std::string& path, ExrHeaderFacts* facts, std::string* what);
// The same from a stream at the file's first byte (an EXR in memory).
bool readExrHeaderFacts(std::istream& in, ExrHeaderFacts* facts, std::string* what);

} // namespace tyndall::image::detail
