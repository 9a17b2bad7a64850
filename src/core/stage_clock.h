// Timing a sequence of stages: each lap() records the wall-clock time since the previous one (or the start).
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "core/report.h"

namespace vkmorph {

class StageClock {
public:
    explicit StageClock(std::vector<StageTime>& into) : into_(into), last_(std::chrono::steady_clock::now()) {}

    // Records `stage` as having taken the time since the last lap; returns that time in milliseconds.
    double lap(std::string stage) {
        const auto now = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
        into_.push_back({std::move(stage), ms});
        last_ = now;
        return ms;
    }
    // Starts the next stage from now (time since the last lap is not counted).
    void restart() { last_ = std::chrono::steady_clock::now(); }

private:
    std::vector<StageTime>& into_;
    std::chrono::steady_clock::time_point last_;
};

} // namespace vkmorph
