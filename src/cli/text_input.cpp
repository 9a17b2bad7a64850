#include "cli/text_input.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "vkmorph/vkmorph.hpp"

namespace vkmorph::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kChunk = std::size_t{1} << 16;

std::unique_ptr<std::ifstream> openInput(const std::string& path, const std::string& what) {
    const std::string name = inputName(path);
    const std::string file = path == "-" ? "/dev/stdin" : path;
    std::error_code error;
    const fs::file_status status = fs::status(file, error);
    if (status.type() == fs::file_type::not_found) throw inputError(name, 0, "no such file");
    if (fs::is_directory(status)) throw inputError(name, 0, "is a directory, not a " + what);
    // A device such as /dev/zero would never end; a pipe is read up to the limit. Stdin may be a terminal.
    if (path != "-" && fs::exists(status) && !fs::is_regular_file(status) && status.type() != fs::file_type::fifo)
        throw inputError(name, 0, "is not a regular file");
    errno = 0;
    auto in = std::make_unique<std::ifstream>(file, std::ios::binary);
    if (!*in)
        throw inputError(name, 0, "cannot open the " + what + (errno ? std::string(": ") + std::strerror(errno) : ""));
    return in;
}

[[noreturn]] void tooLarge(const std::string& name, const std::string& what, const TextLimits& limits) {
    throw inputError(name, 0, "larger than " + describeBytes(limits.maxTotal) + ", the most a " + what + " may hold");
}

} // namespace

std::string describeBytes(std::size_t bytes) {
    if (bytes >= (std::size_t{1} << 30) && bytes % (std::size_t{1} << 30) == 0)
        return std::to_string(bytes >> 30) + " GiB";
    if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    return std::to_string(bytes) + " bytes";
}

std::string inputName(const std::string& path) { return path == "-" ? "stdin" : path; }

std::string readTextInput(const std::string& path, const std::string& what, const TextLimits& limits) {
    LineReader lines(path, what, {.maxLine = limits.maxTotal, .maxTotal = limits.maxTotal});
    std::string text, line;
    std::size_t number = 0;
    bool first = true;
    while (lines.next(line, number)) {
        if (!first) text += '\n';
        text += line;
        first = false;
    }
    return text;
}

LineReader::LineReader(const std::string& path, const std::string& what, const TextLimits& limits)
    : name_(inputName(path)), what_(what), limits_(limits), in_(openInput(path, what)) {}

LineReader::LineReader(std::unique_ptr<std::istream> in, const std::string& name, const std::string& what,
                       const TextLimits& limits)
    : name_(name), what_(what), limits_(limits), in_(std::move(in)) {}

LineReader::~LineReader() = default;

bool LineReader::fill() {
    if (ended_) return false;
    if (start_ > 0) { // keep only the line in progress
        buffer_.erase(0, start_);
        start_ = 0;
    }
    char chunk[kChunk];
    in_->read(chunk, sizeof chunk);
    const auto got = static_cast<std::size_t>(in_->gcount());
    if (got == 0) {
        if (in_->bad()) throw inputError(name_, number_ + 1, "cannot be read: " + std::string(std::strerror(errno)));
        ended_ = true;
        return false;
    }
    total_ += got;
    if (total_ > limits_.maxTotal) tooLarge(name_, what_, limits_);
    buffer_.append(chunk, got);
    return true;
}

bool LineReader::next(std::string& line, std::size_t& number) {
    std::size_t searched = start_;
    for (;;) {
        const std::size_t end = buffer_.find('\n', searched);
        if (end != std::string::npos) {
            if (end - start_ > limits_.maxLine) break;
            line.assign(buffer_, start_, end - start_);
            start_ = end + 1;
            number = ++number_;
            return true;
        }
        if (buffer_.size() - start_ > limits_.maxLine) break;
        searched = buffer_.size() - start_; // after fill() the line in progress begins at 0
        if (!fill()) {
            if (start_ >= buffer_.size()) return false;
            line.assign(buffer_, start_, std::string::npos); // a last line without '\n'
            start_ = buffer_.size();
            number = ++number_;
            return true;
        }
    }
    if (limits_.maxLine >= limits_.maxTotal) tooLarge(name_, what_, limits_);
    throw inputError(name_, number_ + 1,
                     "the line is longer than " + describeBytes(limits_.maxLine) + ", the most a " + what_ +
                         " line may hold");
}

} // namespace vkmorph::cli
