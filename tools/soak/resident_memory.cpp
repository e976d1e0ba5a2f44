#include "resident_memory.h"

#include <cstdio>

#include <unistd.h>

namespace tyndall::soak {

uint64_t residentBytes() {
    std::FILE* file = std::fopen("/proc/self/statm", "r");
    if (!file) return 0;
    unsigned long long size = 0, resident = 0;
    const int read = std::fscanf(file, "%llu %llu", &size, &resident);
    std::fclose(file);
    if (read != 2) return 0;
    return uint64_t(resident) * uint64_t(sysconf(_SC_PAGESIZE));
}

} // namespace tyndall::soak
