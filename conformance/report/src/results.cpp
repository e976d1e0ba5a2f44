#include "tyndall/report/results.h"

#include <cmath>
#include <utility>

#include "bounds.h"
#include "number_text.h"

namespace tyndall::report {
namespace {

void checkBound(const char* metric, double value, double bound,
                std::vector<std::string>& failures) {
    if (boundStatus(value, bound) != BoundStatus::Exceeded) return;
    if (std::isnan(value)) {
        failures.push_back(std::string(metric) + " NaN, bound " + numberText(bound, 6));
        return;
    }
    const int digits = distinguishingDigits(value, bound);
    failures.push_back(std::string(metric) + " " + numberText(value, digits) + " > " +
                       numberText(bound, digits));
}

void checkTemporalBound(const char* metric, const TemporalStability& temporal, double value,
                        double bound, std::vector<std::string>& failures) {
    if (temporalBoundStatus(temporal.measured, value, bound) != BoundStatus::Exceeded) return;
    if (!temporal.measured) {
        failures.push_back(std::string(metric) + " not measured, bound " + numberText(bound, 6));
        return;
    }
    checkBound(metric, value, bound, failures);
}

} // namespace

void checkTolerances(CaseResult& result) {
    const Tolerances& bounds = result.tolerances;
    std::vector<std::string> failures;
    checkBound("SMAPE", result.smape, bounds.smape, failures);
    checkBound("relMSE", result.relMse, bounds.relMse, failures);
    checkBound("p99 relative error", result.p99RelativeError, bounds.p99RelativeError, failures);
    checkBound("median relative error", result.p50RelativeError, bounds.p50RelativeError,
               failures);
    checkBound("max absolute error", result.maxAbsoluteError, bounds.maxAbsoluteError, failures);
    if (countBoundStatus(result.nanInfCount, bounds.maxNanInf, kNanInfNotChecked) ==
        BoundStatus::Exceeded)
        failures.push_back("NaN/Inf count " + std::to_string(result.nanInfCount) + " > " +
                           std::to_string(bounds.maxNanInf));
    checkTemporalBound("temporal mean change", result.temporal, result.temporal.meanChange,
                       bounds.temporalMeanChange, failures);
    checkTemporalBound("temporal p99 change", result.temporal, result.temporal.p99Change,
                       bounds.temporalP99Change, failures);
    result.passed = failures.empty();
    result.failures = std::move(failures);
}

} // namespace tyndall::report
