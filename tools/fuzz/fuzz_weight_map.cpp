// libFuzzer target for weight maps: bytes -> vkmorph::cli::weightMapFromText.
//
// A bug is: anything but an Input Error naming the map escaping, a value outside 0..1 read back, a sanitizer report,
// a hang or a blow-up in memory.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "cli/render_job.h"
#include "core/error.h"

namespace {

[[noreturn]] void bug(const std::string& what) {
    std::fprintf(stderr, "fuzz_weight_map: %s\n", what.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        for (float value : vkmorph::cli::weightMapFromText(text, "fuzz.weights"))
            if (!(value >= 0.0f && value <= 1.0f)) bug("a value outside 0..1: " + std::to_string(value));
    } catch (const vkmorph::Error& e) {
        if (e.kind() != vkmorph::ErrorKind::Input || !std::string_view(e.what()).starts_with("fuzz.weights:"))
            bug(std::string("not an Input error naming the map and line: ") + e.what());
    } catch (const std::exception& e) {
        bug(std::string("not a vkmorph::Error: ") + e.what());
    }
    return 0;
}
