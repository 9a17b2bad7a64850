// A reader that goes away (ffmpeg fails, `| head -c 100`) must end the run with an error, not kill it silently
// with SIGPIPE or crash. The CLI ignores SIGPIPE, as these tests do, so that a write fails with EPIPE instead.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>

#include <unistd.h>

#include "io/frame_sink.h"
#include "io_test_support.h"

using namespace vkmorph;
using vkmorph::test::errorOf;

namespace {

// Ignores SIGPIPE for the life of the object.
struct IgnoreSigpipe {
    void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
    ~IgnoreSigpipe() { std::signal(SIGPIPE, previous); }
};

OutputSpec stdoutSpec(const std::string& format, std::uint32_t width, std::uint32_t height) {
    return {.out = "-", .format = format, .frameCount = 3, .width = width, .height = height};
}

} // namespace

TEST_CASE("writing Y4M into a pipe whose reader closed is a runtime error", "[io][stream]") {
    IgnoreSigpipe ignore;
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    ::close(fds[0]);
    std::FILE* stream = ::fdopen(fds[1], "wb");
    REQUIRE(stream);
    auto sink = makeFrameSink(stdoutSpec("y4m", 16, 16), stream);
    auto error = errorOf([&] { sink->write(0, test::solidFrame(16, 16, 1, 2, 3)); });
    std::fclose(stream);
    REQUIRE(error);
    CHECK(error->kind() == ErrorKind::Runtime);
    CHECK_THAT(error->what(), Catch::Contains("stdout: cannot write frame 0: the reading end of the pipe was closed"));
}

TEST_CASE("writing raw RGBA into a reader that exits is a runtime error", "[io][stream]") {
    IgnoreSigpipe ignore;
    // `true` reads nothing and exits; a 256 KiB frame cannot fit in the pipe's buffer, so the write must fail.
    std::FILE* stream = ::popen("true", "w");
    REQUIRE(stream);
    auto sink = makeFrameSink(stdoutSpec("rgba", 256, 256), stream);
    auto error = errorOf([&] {
        for (std::uint32_t i = 0; i < 3; ++i) sink->write(i, test::solidFrame(256, 256, 9, 9, 9));
    });
    ::pclose(stream);
    REQUIRE(error);
    CHECK(error->kind() == ErrorKind::Runtime);
    CHECK_THAT(error->what(), Catch::Contains("the reading end of the pipe was closed"));
}
