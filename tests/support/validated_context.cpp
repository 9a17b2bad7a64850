#include "support/validated_context.h"

#include <memory>

namespace vkmorph::test {

gpu::Context& validatedContext() {
    // One context for the whole test process: instance and device creation under the validation layer is slow.
    static std::unique_ptr<gpu::Context> context =
        std::make_unique<gpu::Context>(gpu::ContextOptions{.validation = true});
    return *context;
}

std::filesystem::path testOutputDir(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(VKMORPH_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace vkmorph::test
