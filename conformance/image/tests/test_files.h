// Scratch file paths for tests: a directory unique to the test process (parallel ctest runs do not
// collide), removed when the process exits.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

class ScratchDirectory {
  public:
    ScratchDirectory()
        : path_(std::filesystem::temp_directory_path() /
                ("tyndall_image_tests_" + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path_);
    }
    ~ScratchDirectory() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDirectory(const ScratchDirectory&) = delete;
    ScratchDirectory& operator=(const ScratchDirectory&) = delete;
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

inline std::string scratchPath(const std::string& name) {
    static const ScratchDirectory directory;
    return (directory.path() / name).string();
}
