// The hostile-input table (docs/reliability.md), end to end through the CLI: every row exits 2 with a clear error that
// names the file (and the line where there is one), and writes nothing. Rows that other tests check at a lower
// level, or through the CLI with a weaker check, say so; here each is one test, with the whole contract checked.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/png.h"
#include "support/cli_runner.h"
#include "support/validated_context.h"

extern char** environ;

using namespace vkmorph;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// A CLI run with the peak resident memory of the process, to show that nothing was allocated for what a file
// merely declares. vkmorph_peak_rss starts the CLI and measures it: a process started from this one would count
// this one's memory, as large as the tests before have made it.
struct MeasuredRun {
    int exitCode = -1;
    std::string output;
    long maxRssKiB = 0; // KiB; 0 where it could not be measured
};

MeasuredRun runMeasured(const std::string& args, const fs::path& dir) {
    const fs::path log = dir / "cli-output.txt", peak = dir / "cli-peak-rss.txt";
    fs::remove(peak);
    const std::string command = "cd '" + dir.string() + "' && VKMORPH_VALIDATE=1 exec '" VKMORPH_PEAK_RSS_PATH "' '" +
                                peak.string() + "' '" VKMORPH_CLI_PATH "' " + args + " > '" + log.string() + "' 2>&1";
    const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
    pid_t pid = 0;
    MeasuredRun run;
    if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return run;
    int status = 0;
    if (waitpid(pid, &status, 0) == pid && WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
    run.output = test::readText(log);
    run.maxRssKiB = fs::exists(peak) ? std::stol(test::readText(peak)) : 0; // 0: not measured (checked)
    return run;
}

std::set<std::string> filesIn(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(entry.path(), dir).string());
    return names;
}

void writeBytes(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string box() { return test::quotedTestData("obj/box.obj"); }

// One row: `vkmorph ARGS --out never-written` in a fresh directory holding `inputs`, expecting exit code 2, an
// error carrying every one of `needles`, and no file or directory besides the inputs and the log.
struct Row {
    std::string name;
    std::vector<std::pair<std::string, std::string>> inputs; // file name, bytes
    std::string args;
    std::vector<std::string> needles;
};

test::CliResult expectInputError(const Row& row) {
    const fs::path dir = test::testOutputDir("hostile-" + row.name);
    for (const auto& [name, bytes] : row.inputs) writeBytes(dir / name, bytes);
    const std::set<std::string> before = filesIn(dir);
    const test::CliResult r = test::runCli(row.args + " --out never-written", dir);
    INFO(row.args << "\n" << r.output);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("vkmorph: error: "));
    for (const std::string& needle : row.needles) CHECK_THAT(r.output, Contains(needle));
    std::set<std::string> after = filesIn(dir);
    after.erase("cli-output.txt");
    CHECK(after == before);
    return r;
}

// UTF-16 code units of ASCII text.
std::string utf16(const std::string& text, bool bigEndian) {
    std::string out;
    for (char c : text) out += bigEndian ? std::string{'\0', c} : std::string{c, '\0'};
    return out;
}

} // namespace

// Also: tests/mesh/test_obj_loader.cpp ("files without vertices are errors", in memory) and test_cli.cpp
// (invalid-empty.obj through the CLI, message only).
TEST_CASE("hostile input: an empty file", "[cli][hostile]") {
    expectInputError({"empty", {{"empty.obj", ""}}, "render empty.obj " + box(),
                      {"empty.obj: no vertices: the file is empty"}});
    expectInputError({"blank", {{"blank.obj", "\n\r\n \t\n"}}, "render blank.obj " + box(),
                      {"blank.obj: no vertices: the file is empty"}});
}

// Also: test_obj_loader.cpp "binary data is an error" (in memory).
TEST_CASE("hostile input: binary garbage", "[cli][hostile]") {
    std::string garbage;
    std::uint32_t x = 12345;
    for (int i = 0; i < 4096; ++i) {
        x = x * 1103515245u + 12345u;
        garbage += char(x >> 24);
    }
    expectInputError({"garbage", {{"garbage.obj", garbage}}, "render garbage.obj " + box(),
                      {"garbage.obj:", "binary data, not a text OBJ file"}});
    // An executable: the ELF header's bytes after a few lines of text; the line is that of the first NUL.
    expectInputError({"elf", {{"elf.obj", kTriangle + "\x7f" "ELF\x02\x01\x01" + std::string(9, '\0')}},
                      "render elf.obj " + box(), {"elf.obj:4: binary data"}});
}

// Also: test_obj_loader.cpp (UTF-16 without a BOM, in memory; the odd byte count is new here).
TEST_CASE("hostile input: UTF-16 without a byte-order mark, and with an odd byte count", "[cli][hostile]") {
    const std::string text = kTriangle + "f 1 2 3\n";
    expectInputError({"utf16-le", {{"utf16le.obj", utf16(text, false)}}, "render utf16le.obj " + box(),
                      {"utf16le.obj:1: binary data, not a text OBJ file (UTF-16 text needs a byte-order mark)"}});
    expectInputError({"utf16-be", {{"utf16be.obj", utf16(text, true)}}, "render " + box() + " utf16be.obj",
                      {"utf16be.obj:1: binary data", "byte-order mark"}});
    // With a BOM, but cut in the middle of a code unit on line 4.
    const std::string odd = "\xFF\xFE" + utf16(text, false) + "f";
    expectInputError({"utf16-odd", {{"odd.obj", odd}}, "render odd.obj " + box(),
                      {"odd.obj:5: invalid UTF-16 text (odd number of bytes)"}});
}

// Also: test_obj_loader.cpp "NaN and infinities are not coordinates" (in memory).
TEST_CASE("hostile input: NaN and infinite coordinates", "[cli][hostile]") {
    expectInputError({"nan", {{"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"}}, "render nan.obj " + box(),
                      {"nan.obj:2: coordinate 'nan' is not a finite number"}});
    expectInputError({"inf", {{"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 -inf 0\nf 1 2 3\n"}}, "render " + box() + " inf.obj",
                      {"inf.obj:3: coordinate '-inf' is not a finite number"}});
    // Finite in the file's decimal, but too large for a float.
    expectInputError({"overflow", {{"big.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n"}}, "render big.obj " + box(),
                      {"big.obj:2: coordinate '1e39' is not a finite number"}});
    expectInputError({"nan-normal", {{"vn.obj", kTriangle + "vn 0 0 NaN\nf 1//1 2//1 3//1\n"}},
                      "render vn.obj " + box(), {"vn.obj:4: normal coordinate 'NaN' is not a finite number"}});
}

// Also: tests/mesh/test_mesh_formats.cpp and test_gltf.cpp (each reader's errors, in memory).
TEST_CASE("hostile input: PLY, STL, OFF and glTF files that are wrong, and files of no format", "[cli][hostile]") {
    const std::string plyHead = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    expectInputError({"ply-range", {{"range.ply", plyHead + "0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"}}, "render range.ply " + box(),
                      {"range.ply:13: vertex index 9 is out of range (3 vertices)"}});
    expectInputError({"ply-declared", {{"huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                                                    "property float x\nproperty float y\nproperty float z\nend_header\n"}},
                      "render huge.ply " + box(), {"huge.ply:3: declares 4000000000 vertex entries, more than the rest of the file can hold"}});
    expectInputError({"stl-cut", {{"cut.stl", std::string(80, ' ') + std::string("\x05\0\0\0", 4) + std::string(60, '\0')}},
                      "render cut.stl " + box(), {"cut.stl: a binary STL file that declares 5 triangles (334 bytes) but has 144 bytes"}});
    expectInputError({"off-nan", {{"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"}}, "render nan.off " + box(),
                      {"nan.off:4: 'nan' is not a finite number"}});
    expectInputError({"gltf-json", {{"bad.gltf", "{\"asset\": {\"version\": \"2.0\"},\n \"nodes\": [1, }"}},
                      "render bad.gltf " + box(), {"bad.gltf:2: not valid JSON at column"}});
    expectInputError({"gltf-buffer", {{"lost.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": "
                                                    "\"lost.bin\", \"byteLength\": 36}]}"}},
                      "render lost.gltf " + box(), {"lost.gltf: not a valid glTF file: File not found : lost.bin"}});
    std::string garbage = "\x01\x02\x03";
    for (int i = 0; i < 300; ++i) garbage += char(i * 37);
    expectInputError({"no-format", {{"blob.dat", garbage}}, "render blob.dat " + box(),
                      {"blob.dat: not a mesh file vkmorph reads: it reads OBJ, PLY, STL, OFF, glTF (.gltf, .glb)"}});
}

// Also: test_obj_loader.cpp "index 0 is an error" (in memory).
TEST_CASE("hostile input: face index 0", "[cli][hostile]") {
    expectInputError({"zero", {{"zero.obj", kTriangle + "f 0 1 2\n"}}, "render zero.obj " + box(),
                      {"zero.obj:4: face index 0 is invalid: OBJ indices start at 1"}});
}

// Also: test_obj_loader.cpp "indices out of range are errors" (in memory), test_cli.cpp (invalid-malformed.obj).
TEST_CASE("hostile input: face index out of range", "[cli][hostile]") {
    expectInputError({"range", {{"range.obj", kTriangle + "f 1 2 4\n"}}, "render range.obj " + box(),
                      {"range.obj:4: face index 4 is out of range (the file has 3 vertices)"}});
    expectInputError({"range-relative", {{"rel.obj", kTriangle + "f -1 -2 -4\n"}}, "render rel.obj " + box(),
                      {"rel.obj:4: face index -4 is out of range (only 3 vertices are declared before this line)"}});
}

// OBJ declares no counts; what a hostile file can "declare" is an index: 10^8 of a vertex, a texture coordinate, a
// normal, or a relative one. None may be taken as a size to allocate: the loader checks them against the vertices
// the file has, and the process stays small (the peak resident memory of the whole CLI process is measured).
TEST_CASE("hostile input: 10^8 declared elements in a small file", "[cli][hostile]") {
    const struct {
        const char* element;
        const char* message;
    } cases[] = {
        {"f 1 2 100000000", "face index 100000000 is out of range (the file has 3 vertices)"},
        {"f 1/100000000 2/1 3/1", "face texture coordinate index 100000000 is out of range (the file has 1 texture"},
        {"f 1//100000000 2//1 3//1", "face normal index 100000000 is out of range (the file has 1 normal)"},
        {"f -100000000 -2 -1", "face index -100000000 is out of range (only 3 vertices are declared before this line)"},
        {"l 1 100000000", "line index 100000000 is out of range"},
        {"p 100000000", "point index 100000000 is out of range"},
    };
    const fs::path dir = test::testOutputDir("hostile-declared");
    for (const auto& c : cases) {
        writeBytes(dir / "declared.obj", kTriangle + "vt 0 0\nvn 0 0 1\n" + c.element + "\n");
        const MeasuredRun r = runMeasured("render declared.obj " + box() + " --out never-written", dir);
        INFO(c.element << "\n" << r.output);
        CHECK(r.exitCode == 2);
        CHECK_THAT(r.output, Contains(std::string("declared.obj:6: ") + c.message));
        CHECK_FALSE(fs::exists(dir / "never-written"));
        // 10^8 of anything would be at least 400 MB; the process, sanitizers and all, stays far below that.
        CHECK(r.maxRssKiB > 0);
        CHECK(r.maxRssKiB < 200 * 1024);
    }
}

// The line is written to the test's directory 1 MiB at a time (the test never holds it), and removed after. The
// loader reads at most its line-length limit of it: it stops at the limit, so the process stays small.
TEST_CASE("hostile input: a 1 GB line", "[cli][hostile]") {
    const fs::path dir = test::testOutputDir("hostile-long-line");
    const fs::path path = dir / "long-line.obj";
    {
        std::ofstream out(path, std::ios::binary);
        out << kTriangle << "v 0 0 0";
        std::string chunk;
        while (chunk.size() < (1u << 20)) chunk += " 0.125";
        // 1000 MiB: below the 1 GiB an OBJ file may be, which a larger one is refused for before it is read.
        for (int i = 0; i < 1000 && out; ++i) out.write(chunk.data(), std::streamsize(chunk.size()));
        out << "\nf 1 2 3\n";
        REQUIRE(out.good());
    }
    REQUIRE(fs::file_size(path) > std::uintmax_t(1000) << 20);
    const MeasuredRun r = runMeasured("render long-line.obj " + box() + " --out never-written", dir);
    fs::remove(path);
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("long-line.obj:4: the line is longer than 16 MiB, the most an OBJ line may hold"));
    CHECK_FALSE(fs::exists(dir / "never-written"));
    CHECK(r.maxRssKiB > 0);
    CHECK(r.maxRssKiB < 256 * 1024);
}

// Also: test_cli.cpp (a missing file through the CLI, message only), test_obj_loader.cpp (loadObj).
TEST_CASE("hostile input: a missing file", "[cli][hostile]") {
    expectInputError({"missing", {}, "render missing.obj " + box(), {"missing.obj: no such file"}});
    expectInputError({"missing-job", {}, "render --job missing.json", {"missing.json"}});
}

// Also: test_obj_loader.cpp "a missing file, a directory" (loadObj).
TEST_CASE("hostile input: a directory", "[cli][hostile]") {
    const fs::path dir = test::testOutputDir("hostile-directory-inputs");
    fs::create_directories(dir / "meshes.obj");
    expectInputError({"directory", {}, "render '" + (dir / "meshes.obj").string() + "' " + box(),
                      {(dir / "meshes.obj").string() + ": is a directory, not a mesh file"}});
    expectInputError({"directory-job", {}, "render --job '" + dir.string() + "'",
                      {dir.string() + ": is a directory, not a job file"}});
}

// Job files are read whole; one that never ends must not be: devices are refused, pipes read up to 16 MiB.
TEST_CASE("hostile input: a job file that never ends", "[cli][hostile][job]") {
    expectInputError({"job-device", {}, "render --job /dev/zero", {"/dev/zero: is not a regular file"}});
    const fs::path dir = test::testOutputDir("hostile-job-endless-pipe");
    const test::CliResult r = test::runScript("\"$VKMORPH\" render --job <(yes) --out never-written", dir);
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("larger than 16 MiB"));
    CHECK_FALSE(fs::exists(dir / "never-written"));
}

// As root every file is readable, so the CLI is run as `nobody` (setpriv) there; without setpriv, or when nobody
// cannot reach the executable, the row is skipped with a warning. Also: test_obj_loader.cpp (loadObj, skipped as
// root).
TEST_CASE("hostile input: an unreadable file", "[cli][hostile]") {
    std::string asUser;
    if (::geteuid() == 0) {
        asUser = "setpriv --reuid=65534 --regid=65534 --clear-groups env";
        const fs::path probe = test::testOutputDir("hostile-unreadable-probe");
        if (test::runCli("--version", probe, asUser).exitCode != 0) {
            WARN("running as root without a way to run vkmorph as nobody (setpriv): unreadable files not tested");
            return;
        }
    }
    const fs::path dir = test::testOutputDir("hostile-unreadable");
    writeBytes(dir / "secret.obj", kTriangle + "f 1 2 3\n");
    fs::permissions(dir / "secret.obj", fs::perms::none);
    const std::set<std::string> before = filesIn(dir);
    const test::CliResult r = test::runCli("render secret.obj " + box() + " --out never-written", dir, asUser);
    fs::permissions(dir / "secret.obj", fs::perms::owner_read | fs::perms::owner_write);
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("secret.obj: cannot be read: Permission denied"));
    std::set<std::string> after = filesIn(dir);
    after.erase("cli-output.txt");
    CHECK(after == before);
}

// Also: test_cli.cpp ("--size 0x0", message only).
TEST_CASE("hostile input: --size 0x0", "[cli][hostile]") {
    expectInputError({"size-zero", {}, "render --size 0x0", {"--size 0x0"}});
    expectInputError({"size-zero-width", {}, "render --size 0x64", {"--size 0x64"}});
}

TEST_CASE("hostile input: a size above the device's maxImageDimension2D", "[cli][hostile][gpu]") {
    const std::uint32_t limit = test::validatedContext().limits().maxImageDimension2D; // lavapipe: 16384
    const std::string width = std::to_string(std::max<std::uint32_t>(20000, limit + 1));
    expectInputError({"size-huge", {}, "render -n 2 --size " + width + "x20",
                      {"image size " + width + "x20 is outside 1.." + std::to_string(limit), "maxImageDimension2D"}});
}

// Also: test_cli.cpp ("--frames 0").
TEST_CASE("hostile input: frame counts of 0 and 10^9", "[cli][hostile]") {
    expectInputError({"frames-zero", {}, "render --frames 0", {"--frames 0: must be 1..1000000"}});
    expectInputError({"frames-billion", {}, "render --frames 1000000000", {"--frames 1000000000: must be 1..1000000"}});
    // A job file has the command line's range, and says so with the file and the key.
    expectInputError({"frames-job", {{"job.json", R"({"frames": 1000000000})"}}, "render --job job.json",
                      {"job.json: 'frames' must be a whole number from 1 to 1000000, not 1000000000"}});
    expectInputError({"frames-job-zero", {{"job.json", R"({"frames": 0})"}}, "render --job job.json",
                      {"job.json: 'frames' must be a whole number from 1 to 1000000, not 0"}});
    expectInputError({"frames-job-huge", {{"job.json", R"({"frames": 18446744073709551615})"}}, "render --job job.json",
                      {"job.json: 'frames' must be a whole number from 1 to 1000000"}});
}

// Also: test_cli_job.cpp "bad job files are input errors naming the file and the key" (more types).
TEST_CASE("hostile input: a job file with values of the wrong type", "[cli][hostile][job]") {
    expectInputError({"job-types", {{"job.json", R"({"frames": "many"})"}}, "render --job job.json",
                      {"job.json: 'frames' must be a whole number from 1 to 1000000, not \"many\""}});
    expectInputError({"job-types-list", {{"job.json", R"({"meshes": "a.obj"})"}}, "render --job job.json",
                      {"job.json: 'meshes' must be a list of strings"}});
    // Too large for a float, and for a double (both found by the fuzzer: tests/data/fuzz-regressions/job/).
    expectInputError({"job-float-overflow", {{"job.json", R"({"edge-width": 1e39})"}}, "render --job job.json",
                      {"job.json: 'edge-width' must be a number, not 1e+39"}});
    expectInputError({"job-number-overflow", {{"job.json", R"({"fps": 1e999})"}}, "render --job job.json",
                      {"job.json: not valid JSON", "number overflow"}});
    expectInputError({"job-not-json", {{"job.json", std::string("\x89PNG\r\n\x1a\n", 8)}}, "render --job job.json",
                      {"job.json:1:1: not valid JSON"}});
}

// Also: test_cli_job.cpp ("fram").
TEST_CASE("hostile input: a job file with unknown keys", "[cli][hostile][job]") {
    expectInputError({"job-keys", {{"job.json", "{\"frames\": 3,\n \"colour\": \"#ffffff\"}"}}, "render --job job.json",
                      {"job.json: unknown key 'colour': did you mean 'color'?"}});
    expectInputError({"job-keys-far", {{"job.json", "{\"frames\": 3,\n \"palette\": \"#ffffff\"}"}},
                      "render --job job.json", {"job.json: unknown key 'palette' (keys: meshes, frames"}});
}

namespace {

// `vkmorph ARGS` (or a bash script, for pipes) in a fresh directory holding `inputs`: exit 2, the error carrying
// every needle, and nothing written besides the inputs and the logs. For commands without --out (info, batch).
test::CliResult expectScriptError(const std::string& name, const std::vector<std::pair<std::string, std::string>>& inputs,
                                  const std::string& script, const std::vector<std::string>& needles) {
    const fs::path dir = test::testOutputDir("hostile-" + name);
    for (const auto& [file, bytes] : inputs) writeBytes(dir / file, bytes);
    const std::set<std::string> before = filesIn(dir);
    const test::CliResult r = test::runScript(script, dir);
    INFO(script << "\n" << r.output);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.output, Contains("vkmorph: error: "));
    for (const std::string& needle : needles) CHECK_THAT(r.output, Contains(needle));
    std::set<std::string> after = filesIn(dir);
    after.erase("script.sh");
    after.erase("script-output.txt");
    CHECK(after == before);
    return r;
}

std::string nested(std::size_t depth) {
    return "{\"frames\": " + std::string(depth, '[') + std::string(depth, ']') + "}";
}

} // namespace

// The value's error message once printed it whole, recursively: 70,000 levels overflowed the stack (exit 139).
TEST_CASE("hostile input: a job value nested 70,000 deep", "[cli][hostile][job]") {
    expectInputError({"job-deep", {{"deep.json", nested(70000)}}, "render --job deep.json",
                      {"deep.json:1:43: values nested more than 32 deep, which no job is"}});
    // As deep as a job may be, the value is refused for its type, and the message shows the start of it.
    expectInputError({"job-deep-32", {{"deep.json", nested(31)}}, "render --job deep.json",
                      {"deep.json: 'frames' must be a whole number"}});
}

// A NUL ends a string where the system reads it: "ok.obj\u0000junk" loaded ok.obj, and an output with one failed only
// after the device was made, naming the part before it.
TEST_CASE("hostile input: a NUL inside a job's string", "[cli][hostile][job]") {
    const std::string ok = box().substr(1, box().size() - 2);
    expectInputError({"job-nul-mesh", {{"job.json", R"({"meshes": [")" + ok + R"(\u0000junk", ")" + ok + R"("]})"}},
                      "render --job job.json", {"job.json: 'meshes' holds a NUL character (\\u0000)"}});
    const test::CliResult r = expectInputError({"job-nul-out", {{"job.json", R"({"out": "a\u0000b/"})"}},
                                                "render --job job.json --print-job", {"job.json: 'out' holds a NUL"}});
    CHECK_THAT(r.output, !Contains("llvmpipe")); // refused before any device was made
}

// Every reader has a limit on a line and on the whole, checked as the bytes arrive, and refuses devices.
TEST_CASE("hostile input: streams that never end", "[cli][hostile]") {
    expectInputError({"weight-map-device", {}, "render --weight-map /dev/zero", {"/dev/zero: is not a regular file"}});
    expectScriptError("batch-device", {}, "\"$VKMORPH\" batch /dev/zero", {"/dev/zero: is not a regular file"});
    // One endless line, through a pipe.
    expectScriptError("weight-map-endless-line", {},
                      "\"$VKMORPH\" render --weight-map <(yes 0.5 | tr '\\n' ' ') --out never-written",
                      {"the line is longer than 16 MiB, the most a weight map line may hold"});
    expectScriptError("batch-endless-line", {}, "\"$VKMORPH\" batch <(yes ' ' | tr -d '\\n')",
                      {":1: the line is longer than 16 MiB, the most a batch file line may hold"});
    // Endless lines: long comments, which cost little to read. (The batch file's 1 GiB: tests/io/test_text_input.cpp,
    // with small limits.)
    expectScriptError("weight-map-endless", {},
                      "\"$VKMORPH\" render --weight-map <(yes \"# $(printf '%4000s' '')\") -o never",
                      {"larger than 64 MiB, the most a weight map may hold"});
    // An OBJ file: a regular one is refused by its size before a byte is read (a sparse file here), a stream when
    // it has brought that much.
    expectScriptError("obj-huge-file", {}, "truncate -s 1100M huge.obj && \"$VKMORPH\" info huge.obj; c=$?; rm huge.obj; exit $c",
                      {"huge.obj: larger than 1 GiB, the most an OBJ file may hold"});
}

// A FIFO is read as any reader reads one: once a writer opens it. With none, vkmorph waits (as cat does; the test
// stops it after 1 s), and a writer that comes later is read.
TEST_CASE("hostile input: a FIFO with no writer", "[cli][hostile]") {
    const fs::path dir = test::testOutputDir("hostile-fifo");
    writeBytes(dir / "tri.obj", kTriangle + "f 1 2 3\n");
    const test::CliResult r = test::runScript("rm -f p.obj; mkfifo p.obj\n"
                                              "timeout 1 \"$VKMORPH\" info p.obj; echo \"no writer: exit $?\"\n"
                                              "timeout 1 \"$VKMORPH\" render --job p.obj; echo \"job: exit $?\"\n"
                                              "(sleep 0.2; cat tri.obj > p.obj) &\n"
                                              "timeout 60 \"$VKMORPH\" info p.obj; echo \"late writer: exit $?\"\n"
                                              "rm p.obj",
                                              dir);
    INFO(r.output);
    CHECK_THAT(r.output, Contains("no writer: exit 124"));
    CHECK_THAT(r.output, Contains("job: exit 124"));
    CHECK_THAT(r.output, Contains("vertices   3"));
    CHECK_THAT(r.output, Contains("late writer: exit 0"));
}

namespace {

// A tetrahedron with edges of `scale` along the axes.
std::string tetrahedron(double scale) {
    std::string text;
    const double corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const auto& c : corners) {
        char line[160];
        std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", c[0] * scale, c[1] * scale, c[2] * scale);
        text += line;
    }
    return text + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}

} // namespace

// Finite coordinates the renderer cannot use are input errors with the reason (too large, too small, too far out
// for the file's numbers to hold the shape); all else renders: a mesh 1e-8 across fills the frame as one 1 across.
TEST_CASE("hostile input: finite but extreme coordinates", "[cli][hostile]") {
    std::string far;
    for (const char* corner : {"v 1e20 0 0", "v 100000000000000000001 0 0", "v 1e20 1 0", "v 1e20 0 1"})
        far += std::string(corner) + "\n";
    expectInputError({"far", {{"far.obj", far + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"}}, "render far.obj",
                      {"far.obj: lies 1e+20 units from the origin but is only 1.41 across", "move it nearer"}});
    expectInputError({"huge", {{"huge.obj", tetrahedron(1e20)}}, "render huge.obj",
                      {"huge.obj: is 1.73e+20 units across: larger than 1e+18"}});
    expectInputError({"tiny", {{"tiny.obj", tetrahedron(1e-12)}}, "render tiny.obj",
                      {"tiny.obj: is 1.73e-12 units across: smaller than 1e-09"}});

    const fs::path dir = test::testOutputDir("hostile-extreme-renders");
    std::size_t covered[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        writeBytes(dir / "tet.obj", tetrahedron(i == 0 ? 1.0 : 1e-8));
        const test::CliResult r = test::runCli("render tet.obj --t 0 -s 32x32 -q -o tet.png", dir);
        INFO(r.output);
        REQUIRE(r.exitCode == 0);
        const RgbaImage image = readPng(dir / "tet.png");
        for (std::size_t p = 0; p < image.pixels.size(); p += 4)
            if (image.pixels[p] != image.pixels[0] || image.pixels[p + 1] != image.pixels[1]) ++covered[i];
    }
    CHECK(covered[0] > 100);
    CHECK(covered[1] == covered[0]);
}
