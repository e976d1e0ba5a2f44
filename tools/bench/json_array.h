// The bench's JSON arrays of records: one element per record, in order.
#pragma once

#include <vector>

#include "json.h" // conformance/report's writer (see tools/CMakeLists.txt)

namespace tyndall::bench {

// A JSON array of toValue(item) for each of `items`, in their order.
template <typename T, typename F>
report::json::Value arrayOf(const std::vector<T>& items, F&& toValue) {
    report::json::Value array = report::json::Value::makeArray();
    array.array.reserve(items.size());
    for (const T& item : items)
        array.array.push_back(toValue(item));
    return array;
}

} // namespace tyndall::bench
