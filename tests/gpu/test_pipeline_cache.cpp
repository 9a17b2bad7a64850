// The pipeline cache saved between runs: where it goes, what is read back, and that a bad file does no harm.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "gpu/pipeline_cache_file.h"
#include "support/cli_runner.h"
#include "support/validated_context.h"

using namespace vkmorph;
namespace fs = std::filesystem;

namespace {

VkPhysicalDeviceProperties someDevice() {
    VkPhysicalDeviceProperties p{};
    p.vendorID = 0x10005;
    p.deviceID = 0x1234;
    for (unsigned i = 0; i < VK_UUID_SIZE; ++i) p.pipelineCacheUUID[i] = std::uint8_t(i * 17);
    return p;
}

void writeCacheBytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::vector<std::uint8_t> headerFor(const VkPhysicalDeviceProperties& device, std::size_t extra) {
    VkPipelineCacheHeaderVersionOne h{};
    h.headerSize = sizeof h;
    h.headerVersion = VK_PIPELINE_CACHE_HEADER_VERSION_ONE;
    h.vendorID = device.vendorID;
    h.deviceID = device.deviceID;
    std::memcpy(h.pipelineCacheUUID, device.pipelineCacheUUID, VK_UUID_SIZE);
    std::vector<std::uint8_t> bytes(sizeof h + extra, 7);
    std::memcpy(bytes.data(), &h, sizeof h);
    return bytes;
}

} // namespace

TEST_CASE("the pipeline cache file is named for the driver and device in the directory given, or is none", "[gpu][cache]") {
    VkPhysicalDeviceProperties device = someDevice();
    fs::path path = gpu::pipelineCachePath("/tmp/xdg-test/vkmorph", device);
    CHECK(path.parent_path() == "/tmp/xdg-test/vkmorph");
    CHECK(path.filename().string() == "pipelines-10005-1234-00112233445566778899aabbccddeeff.bin");
    CHECK(gpu::pipelineCachePath("", device).empty());
}

TEST_CASE("only a cache file written for this device is read back", "[gpu][cache]") {
    fs::path dir = test::testOutputDir("pipeline-cache-read");
    VkPhysicalDeviceProperties device = someDevice();
    fs::path file = dir / "cache.bin";
    CHECK(gpu::readPipelineCache(file, device).empty()); // missing
    writeCacheBytes(file, {1, 2, 3});
    CHECK(gpu::readPipelineCache(file, device).empty()); // short
    writeCacheBytes(file, headerFor(device, 100));
    CHECK(gpu::readPipelineCache(file, device).size() == 32 + 100);
    VkPhysicalDeviceProperties other = device;
    other.pipelineCacheUUID[3] ^= 1; // another driver build
    CHECK(gpu::readPipelineCache(file, other).empty());
    other = device;
    other.deviceID = 0x9999;
    CHECK(gpu::readPipelineCache(file, other).empty());
}

TEST_CASE("a render saves the pipeline cache and survives a damaged one", "[gpu][cache][cli]") {
    fs::path dir = test::testOutputDir("pipeline-cache-cli");
    fs::path cache = dir / "cache";
    std::string env = "XDG_CACHE_HOME=" + cache.string();
    test::CliResult r = test::runCli("render --t 0.5 -s 32x32 -q -o a.png", dir, env);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(cache / "vkmorph")) files.push_back(e.path());
    REQUIRE(files.size() == 1);
    CHECK(fs::file_size(files[0]) >= sizeof(VkPipelineCacheHeaderVersionOne));

    writeCacheBytes(files[0], std::vector<std::uint8_t>(64, 0xab)); // garbage where the cache was
    r = test::runCli("render --t 0.5 -s 32x32 -q -o b.png", dir, env);
    INFO(r.output);
    CHECK(r.exitCode == 0);
    CHECK(fs::is_regular_file(dir / "b.png"));
    std::ifstream in(files[0], std::ios::binary);
    VkPipelineCacheHeaderVersionOne header{};
    in.read(reinterpret_cast<char*>(&header), sizeof header);
    CHECK(header.headerVersion == VK_PIPELINE_CACHE_HEADER_VERSION_ONE); // rewritten whole
}
