#include <catch2/catch.hpp>

#include "io/file_pattern.h"
#include "io/frame_t.h"
#include "io_test_support.h"

using vkmorph::ErrorKind;
using vkmorph::FilePattern;
using vkmorph::test::errorOf;

TEST_CASE("frameT is exactly 0 and 1 at the ends", "[io][pattern]") {
    CHECK(vkmorph::frameT(0, 30) == 0.0f);
    CHECK(vkmorph::frameT(29, 30) == 1.0f);
    CHECK(vkmorph::frameT(1, 3) == 0.5f);
    CHECK(vkmorph::frameT(0, 1) == 0.0f);
    CHECK(vkmorph::frameT(1, 2) == 1.0f);
    CHECK(vkmorph::frameT(999999, 1000000) == 1.0f);
}

TEST_CASE("file patterns expand the frame number as printf would", "[io][pattern]") {
    CHECK(FilePattern("out/f_%04d.png").expand(7) == "out/f_0007.png");
    CHECK(FilePattern("out/f_%04d.png").expand(12345) == "out/f_12345.png");
    CHECK(FilePattern("%d.png").expand(0) == "0.png");
    CHECK(FilePattern("%d.png").expand(1234) == "1234.png");
    CHECK(FilePattern("f%05u.png").expand(42) == "f00042.png");
    CHECK(FilePattern("f%i.png").expand(42) == "f42.png");
    CHECK(FilePattern("f%3d.png").expand(5) == "f  5.png");
    CHECK(FilePattern("100%%/x_%02d_%%.png").expand(3) == "100%/x_03_%.png");
    CHECK(FilePattern("a/b/c_%d").expand(9) == "a/b/c_9");
    CHECK(FilePattern("out/f_%04d.png").numbered());
    CHECK(FilePattern("out/f_%04d.png").text() == "out/f_%04d.png");
}

TEST_CASE("a pattern without a conversion is one file name", "[io][pattern]") {
    FilePattern single("frames/one.png");
    CHECK_FALSE(single.numbered());
    CHECK(single.expand(0) == "frames/one.png");
    CHECK(single.expand(5) == "frames/one.png");
    CHECK(FilePattern("50%%.png").expand(0) == "50%.png");
}

TEST_CASE("dangerous or ambiguous patterns are refused with a message", "[io][pattern]") {
    struct Case {
        std::string pattern;
        std::string message;
    };
    const Case cases[] = {
        {"out/%s.png", "\"%s\" is not allowed"},
        {"out/%n.png", "\"%n\" is not allowed"},
        {"out/%x.png", "\"%x\" is not allowed"},
        {"out/%ld.png", "\"%l\" is not allowed"},
        {"out/%-4d.png", "\"%-\" is not allowed"},
        {"out/%+d.png", "\"%+\" is not allowed"},
        {"out/%*d.png", "\"%*\" is not allowed"},
        {"out/%.3d.png", "\"%.\" is not allowed"},
        {"out/%d_%d.png", "more than one frame-number conversion"},
        {"out/%04d%04d.png", "more than one frame-number conversion"},
        {"out/%123d.png", "at most 2 digits"},
        {"out/f_%", "incomplete conversion \"%\""},
        {"out/f_%04", "incomplete conversion \"%04\""},
        {"out_%03d/frame.png", "must be in the file name"},
    };
    for (const Case& c : cases) {
        INFO(c.pattern);
        auto error = errorOf([&] { FilePattern pattern(c.pattern); });
        REQUIRE(error);
        CHECK(error->kind() == ErrorKind::Usage);
        CHECK_THAT(error->what(), Catch::Contains(c.message) && Catch::Contains(c.pattern));
    }
}
