// The command line's bounded text readers (src/cli/text_input.h), with limits small enough to reach in a test.
#include <catch2/catch.hpp>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/text_input.h"
#include "vkmorph/vkmorph.hpp"

using namespace vkmorph;
using Catch::Matchers::Contains;

namespace {

std::vector<std::string> readAll(const std::string& text, cli::TextLimits limits) {
    cli::LineReader in(std::make_unique<std::istringstream>(text), "in.txt", "batch file", limits);
    std::vector<std::string> lines;
    std::string line;
    std::size_t number = 0;
    while (in.next(line, number)) {
        lines.push_back(line);
        CHECK(number == lines.size());
    }
    return lines;
}

} // namespace

TEST_CASE("LineReader splits lines, with or without a last line end", "[cli][text]") {
    const cli::TextLimits limits{.maxLine = 8, .maxTotal = 1000};
    CHECK(readAll("a\nbb\n\nccc", limits) == std::vector<std::string>{"a", "bb", "", "ccc"});
    CHECK(readAll("a\n", limits) == std::vector<std::string>{"a"});
    CHECK(readAll("", limits).empty());
    // Lines across the reader's 64 KiB chunks.
    const std::string line(1000, 'x');
    std::string text;
    for (int i = 0; i < 200; ++i) text += line + "\n";
    CHECK(readAll(text, {.maxLine = 1000, .maxTotal = 1u << 20}).size() == 200);
}

TEST_CASE("LineReader stops at its line and total limits, naming the line", "[cli][text]") {
    try {
        readAll("ok\n0123456789\n", {.maxLine = 8, .maxTotal = 1000});
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Input);
        CHECK_THAT(e.what(), Contains("in.txt:2: the line is longer than 8 bytes, the most a batch file line may hold"));
    }
    // An endless stream of short lines: the total.
    std::string many;
    for (int i = 0; i < 100000; ++i) many += "{}\n";
    try {
        readAll(many, {.maxLine = 8, .maxTotal = std::size_t{1} << 17});
        FAIL("no error");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Contains("in.txt: larger than 131072 bytes, the most a batch file may hold"));
    }
    CHECK(cli::describeBytes(std::size_t{1} << 30) == "1 GiB");
    CHECK(cli::describeBytes(std::size_t{16} << 20) == "16 MiB");
}
