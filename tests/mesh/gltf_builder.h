// Small glTF 2.0 files written by the tests: one binary buffer, its views and accessors, and the JSON around them,
// as a .gltf with the buffer in a data: URI, beside it in a .bin file, or as a .glb.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace gltftest {

constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126;

inline std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) v |= std::uint8_t(bytes[i + 2]);
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
}

template <class T> std::string bytesOf(const std::vector<T>& values) {
    std::string s(values.size() * sizeof(T), '\0');
    std::memcpy(s.data(), values.data(), s.size());
    return s;
}

struct GltfBuilder {
    std::string bin;
    std::vector<std::string> views, accessors;
    // The rest of the top-level JSON, each a `"key": value` member (meshes, nodes, scenes, animations, ...).
    std::vector<std::string> members;

    int view(const std::string& bytes, int stride = 0) {
        while (bin.size() % 4 != 0) bin += '\0';
        views.push_back("{\"buffer\": 0, \"byteOffset\": " + std::to_string(bin.size()) + ", \"byteLength\": " +
                        std::to_string(bytes.size()) + (stride ? ", \"byteStride\": " + std::to_string(stride) : "") + "}");
        bin += bytes;
        return int(views.size()) - 1;
    }
    // An accessor of `count` elements of `type` ("SCALAR", "VEC3", ...) in view `v` (-1: none); `extra` is more
    // members ("\"normalized\": true", "\"sparse\": {...}").
    int accessor(int v, int componentType, std::size_t count, const std::string& type, const std::string& extra = "",
                 std::size_t byteOffset = 0) {
        std::string a = "{";
        if (v >= 0) a += "\"bufferView\": " + std::to_string(v) + ", \"byteOffset\": " + std::to_string(byteOffset) + ", ";
        a += "\"componentType\": " + std::to_string(componentType) + ", \"count\": " + std::to_string(count) +
             ", \"type\": \"" + type + "\"";
        if (!extra.empty()) a += ", " + extra;
        accessors.push_back(a + "}");
        return int(accessors.size()) - 1;
    }
    template <class T> int data(const std::vector<T>& values, int componentType, const std::string& type,
                                const std::string& extra = "") {
        const std::size_t per = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
        return accessor(view(bytesOf(values)), componentType, values.size() / per, type, extra);
    }

    std::string json(const std::string& bufferUri, std::size_t byteLength) const {
        auto list = [](const std::vector<std::string>& items) {
            std::string s = "[";
            for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
            return s + "]";
        };
        std::string j = "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{" +
                        (bufferUri.empty() ? std::string() : "\"uri\": \"" + bufferUri + "\", ") + "\"byteLength\": " +
                        std::to_string(byteLength) + "}], \"bufferViews\": " + list(views) +
                        ", \"accessors\": " + list(accessors);
        for (const std::string& m : members) j += ", " + m;
        return j + "}";
    }
    // The .gltf text with the buffer inside, as a data: URI.
    std::string embedded() const {
        return json("data:application/octet-stream;base64," + base64(bin), bin.size());
    }
    // The .gltf text naming `binName` beside it.
    std::string external(const std::string& binName) const { return json(binName, bin.size()); }
    std::string glb() const {
        std::string j = json("", bin.size());
        while (j.size() % 4 != 0) j += ' ';
        std::string b = bin;
        while (b.size() % 4 != 0) b += '\0';
        std::string out = "glTF";
        auto u32 = [&out](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
        u32(2);
        u32(std::uint32_t(12 + 8 + j.size() + 8 + b.size()));
        u32(std::uint32_t(j.size()));
        out += "JSON";
        out += j;
        u32(std::uint32_t(b.size()));
        out += std::string("BIN\0", 4);
        out += b;
        return out;
    }
};

} // namespace gltftest
