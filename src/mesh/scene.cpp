#include "mesh/scene.h"

#include <algorithm>

namespace vkmorph {

// glTF 2.0, Appendix C (interpolation): before the first keyframe and after the last the value holds; STEP takes
// the keyframe at or before the time; LINEAR mixes the two around it; CUBICSPLINE is the Hermite spline of the
// values and the tangents scaled by the keyframes' distance.
std::vector<float> sampleWeights(const WeightsAnimation& a, std::size_t targetCount, double seconds) {
    std::vector<float> weights(targetCount, 0.0f);
    const std::size_t keys = a.times.size();
    if (keys == 0 || targetCount == 0) return weights;
    const bool cubic = a.interpolation == Interpolation::CubicSpline;
    const std::size_t stride = targetCount * (cubic ? 3 : 1), valueAt = cubic ? targetCount : 0;
    auto value = [&](std::size_t key, std::size_t k, std::size_t part) {
        return double(a.values[key * stride + part + k]);
    };
    if (seconds <= a.times.front() || keys == 1) {
        for (std::size_t k = 0; k < targetCount; ++k) weights[k] = float(value(0, k, valueAt));
        return weights;
    }
    if (seconds >= a.times.back()) {
        for (std::size_t k = 0; k < targetCount; ++k) weights[k] = float(value(keys - 1, k, valueAt));
        return weights;
    }
    // The keyframe i with times[i] <= seconds < times[i + 1].
    const std::size_t i = std::size_t(std::upper_bound(a.times.begin(), a.times.end(), seconds) - a.times.begin()) - 1;
    const double t0 = a.times[i], t1 = a.times[i + 1], td = t1 - t0;
    const double s = td > 0.0 ? (seconds - t0) / td : 0.0;
    for (std::size_t k = 0; k < targetCount; ++k) {
        double w = 0.0;
        switch (a.interpolation) {
        case Interpolation::Step: w = value(i, k, 0); break;
        case Interpolation::Linear: w = value(i, k, 0) * (1.0 - s) + value(i + 1, k, 0) * s; break;
        case Interpolation::CubicSpline: {
            const double s2 = s * s, s3 = s2 * s;
            const double v0 = value(i, k, targetCount), b0 = value(i, k, 2 * targetCount);
            const double v1 = value(i + 1, k, targetCount), a1 = value(i + 1, k, 0);
            w = (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * td * b0 + (-2 * s3 + 3 * s2) * v1 + (s3 - s2) * td * a1;
            break;
        }
        }
        weights[k] = float(w);
    }
    return weights;
}

} // namespace vkmorph
