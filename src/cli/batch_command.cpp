#include <chrono>
#include <cstdio>
#include <new>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/render_job.h"
#include "cli/environment.h"
#include "cli/interrupt.h"
#include "cli/option_values.h"
#include "cli/text_input.h"

namespace vkmorph::cli {
namespace {

struct BatchOptions {
    std::string file;
    std::string device;
    bool validate = false;
    bool quiet = false;
};

constexpr std::size_t kMaxJobLine = std::size_t{16} << 20; // as a job file
constexpr std::size_t kMaxBatchBytes = std::size_t{1} << 30;

// The device is the batch's: a job that names another (or validation the batch does not do) is an error of that job,
// not an option silently dropped.
void checkDeviceOptions(const RenderJob& job, const BatchOptions& options, const std::string& where) {
    if (!job.device.empty() && job.device != options.device)
        throw Error(ErrorKind::Input, where + ": 'device' is the batch's, not a job's: every job runs on the batch's "
                                              "device (vkmorph batch --device " + job.device + ")");
    if (job.validate && !options.validate)
        throw Error(ErrorKind::Input, where + ": 'validate' is the batch's, not a job's (vkmorph batch --validate)");
}

// One job of the batch: its exit code, and its error message when it failed. Whatever goes wrong stays the job's.
int runOne(const std::string& line, std::size_t number, const BatchOptions& options, Engine& engine,
           std::string& error) {
    const std::string where = inputName(options.file) + ":" + std::to_string(number);
    try {
        RenderJob job = jobFromJson(line, inputName(options.file), number);
        checkDeviceOptions(job, options, where);
        placeBeside(job, options.file);
        if (options.quiet) job.quiet = true;
        return renderJob(job, &engine);
    } catch (const Error& e) {
        error = describe(e);
        return e.exitCode();
    } catch (const std::bad_alloc&) {
        error = "out of memory";
    } catch (const std::exception& e) {
        error = e.what();
    } catch (...) {
        error = "an unknown failure";
    }
    return 1;
}

// One process, one device, one pipeline cache for many jobs: each line of the file is a job in the format of
// `render --job` (a JSON object). A job that fails reports its own error and the batch goes on. SIGINT or SIGTERM
// stops the batch: the job in progress stops between frames, and no further job starts.
int batch(const BatchOptions& options) {
    LineReader in(options.file, "batch file", {.maxLine = kMaxJobLine, .maxTotal = kMaxBatchBytes});
    Engine engine = openEngine(options.device, options.validate);
    installInterruptHandlers();
    std::size_t jobs = 0, failed = 0;
    std::string line;
    const std::string name = inputName(options.file);
    auto started = std::chrono::steady_clock::now();
    std::size_t number = 0;
    int interrupted = 0;
    while (!(interrupted = interruptSignal()) && in.next(line, number)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue; // blank lines
        ++jobs;
        std::string where = name + ":" + std::to_string(number);
        std::string error;
        auto jobStart = std::chrono::steady_clock::now();
        const int code = runOne(line, number, options, engine, error);
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - jobStart).count();
        if (code != 0) {
            ++failed;
            // The job's own errors name the file and line already.
            if (error.starts_with(where + ": ")) error.erase(0, where.size() + 2);
            std::fprintf(stderr, "vkmorph: %s: job failed (exit %d)%s%s\n", where.c_str(), code,
                         error.empty() ? "" : ": ", error.c_str());
        } else if (!options.quiet) {
            std::fprintf(stderr, "vkmorph: %s: job done in %.0f ms\n", where.c_str(), ms);
        }
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (interrupted) {
        std::fprintf(stderr, "vkmorph: batch %s interrupted by signal %d after %zu jobs (%zu failed): no further job "
                             "started\n", name.c_str(), interrupted, jobs, failed);
        return 1;
    }
    if (jobs == 0) throw Error(ErrorKind::Input, name + ": no jobs: a batch file holds one JSON job per line");
    if (!options.quiet || failed)
        std::fprintf(stderr, "vkmorph: batch %s: %zu job%s, %zu failed, %.2f s (%.0f ms per job)\n",
                     name.c_str(), jobs, jobs == 1 ? "" : "s", failed, seconds, jobs ? 1000.0 * seconds / double(jobs) : 0.0);
    return failed ? 1 : 0;
}

} // namespace

void addBatchCommand(CLI::App& app, Action& run) {
    auto options = std::make_shared<BatchOptions>();
    CLI::App* cmd = app.add_subcommand(
        "batch", "Render many jobs (one JSON job per line, as `render --job` reads) in one process, keeping the "
                 "device and pipelines warm; each job succeeds or fails on its own (exit 1 if any failed)");
    cmd->add_option("jobs", options->file, "A JSON-lines file of jobs, or - for stdin; relative paths in a job are "
                                           "relative to the file")->required();
    cmd->add_option("--device", options->device, "Vulkan device for every job: index or part of its name");
    cmd->add_flag("--validate", options->validate, "Enable VK_LAYER_KHRONOS_validation for every job");
    cmd->add_flag("--quiet,-q", options->quiet, "Print nothing but errors");
    cmd->callback([&run, options] { run = [options] { return batch(*options); }; });
}

} // namespace vkmorph::cli
