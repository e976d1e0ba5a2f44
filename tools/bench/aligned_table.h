// The bench's plain-text tables: columns padded to their widest cell.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace tyndall::bench {

// Prints `rows` (the first one the header), one line each: the first column left-aligned, the
// others right-aligned, each of the first row's columns as wide as its widest cell.
inline void printAligned(FILE* out, const std::vector<std::vector<std::string>>& rows) {
    if (rows.empty()) return;
    std::vector<int> widths(rows[0].size(), 0);
    for (const auto& r : rows)
        for (size_t i = 0; i < r.size() && i < widths.size(); ++i)
            widths[i] = std::max(widths[i], int(r[i].size()));
    for (const auto& r : rows) {
        for (size_t i = 0; i < r.size(); ++i)
            std::fprintf(out, i == 0 ? "%-*s" : " %*s", widths[i], r[i].c_str());
        std::fputc('\n', out);
    }
}

} // namespace tyndall::bench
