// Turning the bytes of an OBJ file into the UTF-8 text the parser reads.
#pragma once

#include <string>
#include <string_view>

namespace vkmorph {

// The text of `bytes` as UTF-8 without a byte-order mark: UTF-8 (BOM or not) is returned as it is, UTF-16 with
// a BOM is transcoded into `storage` (the result then points there). Throws an Input error when the bytes are
// not text: control characters other than whitespace (NUL above all), or broken UTF-16.
std::string_view decodeObjText(std::string_view bytes, const std::string& sourceName, std::string& storage);

} // namespace vkmorph
