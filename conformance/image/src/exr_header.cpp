#include "exr_header.h"

#include <cstring>
#include <fstream>
#include <vector>

namespace tyndall::image::detail {
namespace {

constexpr unsigned char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr uint32_t kTiled = 0x200, kLongNames = 0x400, kNonImage = 0x800, kMultiPart = 0x1000;

int32_t littleEndian32(const unsigned char* p) {
    return int32_t(uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 |
                   uint32_t(p[3]) << 24);
}

// A bounded cursor over the header's bytes.
class Reader {
  public:
    explicit Reader(std::istream& file) : file_(file) {}
    bool bytes(void* out, size_t count) {
        if (count > kMaxExrHeaderBytes - used_) return false;
        used_ += count;
        return bool(file_.read(static_cast<char*>(out), std::streamsize(count)));
    }
    // A NUL-terminated string of at most maxChars characters.
    bool text(std::string* out, size_t maxChars) {
        out->clear();
        for (;;) {
            char c = 0;
            if (!bytes(&c, 1)) return false;
            if (c == '\0') return true;
            if (out->size() >= maxChars) return false;
            out->push_back(c);
        }
    }
    bool skip(size_t count) {
        if (count > kMaxExrHeaderBytes - used_) return false;
        used_ += count;
        return bool(file_.seekg(std::streamoff(count), std::ios::cur));
    }

  private:
    std::istream& file_;
    size_t used_ = 0;
};

} // namespace

bool readExrHeaderFacts(const std::string& path, ExrHeaderFacts* facts, std::string* what) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return *what = "cannot open", false;
    return readExrHeaderFacts(file, facts, what);
}

bool readExrHeaderFacts(std::istream& file, ExrHeaderFacts* facts, std::string* what) {
    Reader reader(file);
    unsigned char start[8];
    if (!reader.bytes(start, sizeof start) || std::memcmp(start, kMagic, 4) != 0)
        return *what = "not an OpenEXR file (no magic number)", false;
    const uint32_t flags = uint32_t(littleEndian32(start + 4));
    facts->multiPartOrDeep = (flags & (kNonImage | kMultiPart)) != 0;
    facts->tiled = (flags & kTiled) != 0;
    const size_t maxName = (flags & kLongNames) ? 255 : 31;
    bool haveWindow = false;
    for (;;) {
        std::string name, type;
        if (!reader.text(&name, maxName))
            return *what = "header cut short or larger than " +
                           std::to_string(kMaxExrHeaderBytes) + " bytes",
                   false;
        if (name.empty()) break; // the header's end
        unsigned char size[4];
        if (!reader.text(&type, maxName) || !reader.bytes(size, 4))
            return *what = "header cut short in attribute '" + name + "'", false;
        const int32_t bytes = littleEndian32(size);
        if (bytes < 0) return *what = "attribute '" + name + "' has a negative size", false;
        if (name == "dataWindow") {
            unsigned char box[16];
            if (type != "box2i" || bytes != 16 || !reader.bytes(box, 16))
                return *what = "attribute 'dataWindow' is not a box2i", false;
            const int64_t xMin = littleEndian32(box), yMin = littleEndian32(box + 4);
            const int64_t xMax = littleEndian32(box + 8), yMax = littleEndian32(box + 12);
            facts->width = xMax - xMin + 1;
            facts->height = yMax - yMin + 1;
            haveWindow = true;
        } else if (name == "channels" && type == "chlist") {
            // Entries: name NUL, pixel type (int32), pLinear (1 byte), 3 reserved, x and y
            // sampling (int32 each); a NUL ends the list.
            size_t left = size_t(bytes);
            for (;;) {
                std::string channel;
                if (left == 0 || !reader.text(&channel, maxName))
                    return *what = "attribute 'channels' is cut short", false;
                if (channel.size() + 1 > left)
                    return *what = "attribute 'channels' overruns its size", false;
                left -= channel.size() + 1;
                if (channel.empty()) break;
                unsigned char entry[16];
                if (left < sizeof entry || !reader.bytes(entry, sizeof entry))
                    return *what = "attribute 'channels' is cut short", false;
                left -= sizeof entry;
                ++facts->channels;
                facts->subsampled = facts->subsampled || littleEndian32(entry + 8) != 1 ||
                                    littleEndian32(entry + 12) != 1;
            }
            if (left != 0 && !reader.skip(left))
                return *what = "header cut short in attribute 'channels'", false;
        } else if (!reader.skip(size_t(bytes))) {
            return *what = "header cut short in attribute '" + name + "'", false;
        }
    }
    if (!haveWindow) return *what = "no dataWindow in the header", false;
    return true;
}

} // namespace tyndall::image::detail
