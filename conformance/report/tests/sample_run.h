// Results for tests, and scratch files unique per test process (parallel ctest runs).
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

#include "tyndall/report/results.h"

inline tyndall::report::CaseResult sampleCase(const std::string& name, const std::string& preset,
                                              double totalMs, double smape) {
    tyndall::report::CaseResult c;
    c.caseName = name;
    c.note = "stresses " + name;
    c.preset = preset;
    c.backend = "vulkan";
    c.smape = smape;
    c.relMse = smape * 2.0;
    c.p99RelativeError = smape * 10.0;
    c.maxAbsoluteError = 0.5;
    c.gpu = {0.1, totalMs * 0.7, totalMs * 0.2, totalMs, true};
    c.cpuMs = 0.25;
    c.tolerances.smape = 0.01;
    c.passed = smape <= 0.01;
    return c;
}

inline std::filesystem::path scratchFolder() {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("tyndall_report_tests_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}
