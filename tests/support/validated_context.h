// The Vulkan context every GPU test uses: validation layer and synchronization validation on, messages counted.
#pragma once

#include <cstdint>
#include <filesystem>

#include "gpu/context.h"

namespace vkmorph::test {

// Validation is always on in tests; VKMORPH_DEVICE picks the device as in the CLI.
gpu::Context& validatedContext();

// Messages since the test began (call resetValidationCount at its start through the ValidationScope below).
struct ValidationScope {
    gpu::Context& context;
    std::uint32_t before;
    explicit ValidationScope(gpu::Context& c) : context(c), before(c.validationMessageCount()) {}
    std::uint32_t messages() const { return context.validationMessageCount() - before; }
};

// A fresh directory under the build tree for a test's output files.
std::filesystem::path testOutputDir(const std::string& name);

} // namespace vkmorph::test
