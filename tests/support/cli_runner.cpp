#include "support/cli_runner.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace vkmorph::test {

CliResult runCli(const std::string& args, const std::filesystem::path& workDir, const std::string& environment) {
    std::filesystem::path log = workDir / "cli-output.txt";
    std::string command = "cd '" + workDir.string() + "' && " + environment + " VKMORPH_VALIDATE=1 '" VKMORPH_CLI_PATH
                          "' " + args + " > '" + log.string() + "' 2>&1";
    int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(log)};
}

CliResult runScript(const std::string& script, const std::filesystem::path& workDir) {
    std::filesystem::path file = workDir / "script.sh";
    std::ofstream(file) << "export VKMORPH_VALIDATE=1\nVKMORPH='" VKMORPH_CLI_PATH "'\n" << script << "\n";
    std::filesystem::path log = workDir / "script-output.txt";
    std::string command = "cd '" + workDir.string() + "' && bash script.sh > '" + log.string() + "' 2>&1";
    int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(log)};
}

std::string testData(const std::string& relative) { return std::string(VKMORPH_TEST_DATA_DIR) + "/" + relative; }
std::string quotedTestData(const std::string& relative) { return "'" + testData(relative) + "'"; }

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace vkmorph::test
