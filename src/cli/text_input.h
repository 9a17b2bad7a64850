// Reading the command line's own text inputs (job files, batch files, weight maps) with bounded memory: each has a
// limit on a line and on the whole, checked as the bytes arrive, so that a stream that never ends (a pipe, stdin)
// stops with an error naming the limit instead of filling the memory. Devices (/dev/zero) are refused outright;
// regular files, FIFOs and "-" (stdin) are read. A FIFO is opened as any reader opens it: it waits for a writer.
#pragma once

#include <cstddef>
#include <istream>
#include <memory>
#include <string>

namespace vkmorph::cli {

struct TextLimits {
    std::size_t maxLine;  // bytes in one line
    std::size_t maxTotal; // bytes in the whole input
};

// "1 MiB", "16 MiB", "1 GiB" for messages.
std::string describeBytes(std::size_t bytes);

// The name of an input in messages: "stdin" for "-", else the path.
std::string inputName(const std::string& path);

// Reads the whole input. `what` names it in messages ("job file"). Throws an Input Error naming the file.
std::string readTextInput(const std::string& path, const std::string& what, const TextLimits& limits);

// Reads an input line by line (without the '\n'), holding at most one line and one chunk.
class LineReader {
public:
    LineReader(const std::string& path, const std::string& what, const TextLimits& limits);
    // Over text already open (in memory, for tests and fuzzing); `name` is used in messages.
    LineReader(std::unique_ptr<std::istream> in, const std::string& name, const std::string& what,
               const TextLimits& limits);
    ~LineReader();
    // The next line and its number (from 1); false at the end. Throws an Input Error past a limit or on a read error.
    bool next(std::string& line, std::size_t& number);

private:
    bool fill();

    std::string name_, what_;
    TextLimits limits_;
    std::unique_ptr<std::istream> in_;
    std::string buffer_;
    std::size_t start_ = 0;   // where the next line begins in buffer_
    std::size_t total_ = 0;   // bytes read so far
    std::size_t number_ = 0;  // lines returned so far
    bool ended_ = false;
};

} // namespace vkmorph::cli
