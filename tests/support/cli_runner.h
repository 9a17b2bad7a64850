// Running the vkmorph executable from tests.
#pragma once

#include <filesystem>
#include <string>

namespace vkmorph::test {

struct CliResult {
    int exitCode = -1;
    std::string output; // stdout and stderr together
};

// Runs `vkmorph ARGS` in `workDir` with validation on (VKMORPH_VALIDATE=1: any message makes it exit non-zero).
// `environment` is prefixed to the command line, e.g. "VK_ICD_FILENAMES=/nowhere".
CliResult runCli(const std::string& args, const std::filesystem::path& workDir, const std::string& environment = "");

// Runs a bash script in `workDir` (for pipelines), with $VKMORPH the executable and VKMORPH_VALIDATE=1; the
// result is the script's exit code and everything it printed.
CliResult runScript(const std::string& script, const std::filesystem::path& workDir);

// Path of a file under tests/data.
std::string testData(const std::string& relative);
// The same in single quotes, for a command line.
std::string quotedTestData(const std::string& relative);

std::string readText(const std::filesystem::path& path);

} // namespace vkmorph::test
