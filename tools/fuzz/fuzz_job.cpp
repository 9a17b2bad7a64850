// libFuzzer target for job files: bytes -> vkmorph::cli::jobFromJson (as a job file, and as a line of a batch file)
// -> toRenderSettings, and the printed job (toJson) must read back and print the same bytes, as `--print-job`
// promises. Values nested past the job's depth limit must be refused (the seeds nested-*.json start near it).
//
// A bug is: anything but a vkmorph::Error escaping (a std::exception from nlohmann::json, say), an input error
// that does not name the file, a printed job that does not read back the same, a sanitizer report, a hang or a
// blow-up in memory.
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
    std::fprintf(stderr, "fuzz_job: %s\n", what.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    vkmorph::cli::RenderJob job;
    try {
        job = vkmorph::cli::jobFromJson(text, "fuzz.json");
    } catch (const vkmorph::Error& e) {
        if (e.kind() != vkmorph::ErrorKind::Input || !std::string_view(e.what()).starts_with("fuzz.json"))
            bug(std::string("not an Input error naming the file: ") + e.what());
        return 0;
    } catch (const std::exception& e) {
        bug(std::string("jobFromJson: not a vkmorph::Error: ") + e.what());
    }

    // The same text as a line of a batch file: its errors name the file and that line.
    if (text.find('\n') == std::string::npos) {
        try {
            vkmorph::cli::jobFromJson(text, "fuzz.jsonl", 7);
        } catch (const vkmorph::Error& e) {
            if (e.kind() != vkmorph::ErrorKind::Input || !std::string_view(e.what()).starts_with("fuzz.jsonl:7:"))
                bug(std::string("a batch line's error does not name the file and line: ") + e.what());
        } catch (const std::exception& e) {
            bug(std::string("jobFromJson (a batch line): not a vkmorph::Error: ") + e.what());
        }
    }

    try {
        const std::string printed = vkmorph::cli::toJson(job);
        const std::string again = vkmorph::cli::toJson(vkmorph::cli::jobFromJson(printed, "printed.json"));
        if (again != printed) bug("the printed job reads back differently:\n" + printed + "---\n" + again);
    } catch (const std::exception& e) {
        bug(std::string("the printed job does not read back: ") + e.what());
    }

    try {
        vkmorph::cli::toRenderSettings(job);
    } catch (const vkmorph::Error& e) {
        if (e.kind() != vkmorph::ErrorKind::Usage && e.kind() != vkmorph::ErrorKind::Input)
            bug(std::string("toRenderSettings: not a usage or input error: ") + e.what());
    } catch (const std::exception& e) {
        bug(std::string("toRenderSettings: not a vkmorph::Error: ") + e.what());
    }
    return 0;
}
