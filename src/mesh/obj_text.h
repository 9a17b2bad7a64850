// Turning the bytes of an OBJ file into the UTF-8 text the parser reads.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace vkmorph {

// The longest line vkmorph reads, in bytes. Far longer than any real OBJ line (a face of a million corners fits),
// and small enough that a file of one endless line fails after reading that much, not after filling the memory.
inline constexpr std::size_t kMaxObjLineBytes = std::size_t{16} << 20;
// What the error says, after "file:line: ".
inline constexpr const char* kObjLineTooLong = "the line is longer than 16 MiB, the most an OBJ line may hold";

// The largest OBJ file vkmorph reads: about 15 M vertices with their faces, more than the morph of a pair this size
// computes in a reasonable time; a stream that never ends (a pipe) stops here rather than filling the memory.
inline constexpr std::size_t kMaxObjFileBytes = std::size_t{1} << 30;
inline constexpr const char* kObjFileTooLarge = "larger than 1 GiB, the most an OBJ file may hold";

// Counts line ends ("\n", "\r\n" or a lone "\r", as the parser does) over bytes given in pieces, and finds a line
// longer than kMaxObjLineBytes as soon as its bytes arrive, so that a reader can stop there.
class ObjLineLimit {
public:
    // Throws an Input error "sourceName:line: the line is longer than 16 MiB..." when `bytes` makes a line too long.
    void add(std::string_view bytes, const std::string& sourceName);

private:
    std::size_t line_ = 1;          // the line the next byte is on
    std::size_t length_ = 0;        // bytes of it so far
    bool afterCarriageReturn_ = false;
};

// The text of `bytes` as UTF-8 without a byte-order mark: UTF-8 (BOM or not) is returned as it is, UTF-16 with
// a BOM is transcoded into `storage` (the result then points there). Throws an Input error when the bytes are
// not text: control characters other than whitespace (NUL above all), or broken UTF-16, or a line longer than
// kMaxObjLineBytes (unless `lineLengthsChecked`: an ObjLineLimit has seen the bytes already, as they were read).
std::string_view decodeObjText(std::string_view bytes, const std::string& sourceName, std::string& storage,
                               bool lineLengthsChecked = false);

} // namespace vkmorph
