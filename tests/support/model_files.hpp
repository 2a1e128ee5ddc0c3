// Small glTF 2.0 and PLY files written by the tests themselves: a glTF
// document (nlohmann::json) with one binary buffer, as .gltf with the buffer
// embedded (data: URI) or external (.bin), or as .glb; the ASCII and binary
// little-endian PLY of a mesh.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace clr::test {

// A glTF document under construction: append() adds typed data to the one
// buffer and returns the accessor's index.
struct GltfBuilder {
  nlohmann::json doc = {{"asset", {{"version", "2.0"}}},         {"scene", 0},
                        {"scenes", nlohmann::json::array()},     {"nodes", nlohmann::json::array()},
                        {"meshes", nlohmann::json::array()},     {"accessors", nlohmann::json::array()},
                        {"bufferViews", nlohmann::json::array()}};
  std::string bin;

  // `type` "VEC3", "VEC2" or "SCALAR"; floats (component 5126) or, for
  // indices, unsigned ints (5125).
  int append_floats(const std::vector<float>& v, const std::string& type) {
    const int n = type == "VEC3" ? 3 : type == "VEC2" ? 2 : 1;
    nlohmann::json acc = {{"componentType", 5126}, {"count", v.size() / n}, {"type", type}};
    if (n == 3) { // glTF requires min/max on positions; harmless elsewhere
      std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
      for (std::size_t i = 0; i < v.size(); ++i) {
        lo[i % 3] = std::min(lo[i % 3], v[i]);
        hi[i % 3] = std::max(hi[i % 3], v[i]);
      }
      acc["min"] = lo;
      acc["max"] = hi;
    }
    return add(v.data(), v.size() * 4, acc);
  }
  int append_indices(const std::vector<std::uint32_t>& v) {
    return add(v.data(), v.size() * 4, {{"componentType", 5125}, {"count", v.size()}, {"type", "SCALAR"}});
  }

  // Serialises with the buffer as `uri` (empty: none, for .glb) of bin's size.
  std::string gltf_text(const std::string& uri) const {
    nlohmann::json d = doc;
    d["buffers"] = {{{"byteLength", bin.size()}}};
    if (!uri.empty())
      d["buffers"][0]["uri"] = uri;
    return d.dump();
  }
  std::string embedded() const { return gltf_text("data:application/octet-stream;base64," + base64(bin)); }
  std::string glb() const {
    std::string json = gltf_text("");
    json.resize((json.size() + 3) / 4 * 4, ' ');
    std::string data = bin;
    data.resize((data.size() + 3) / 4 * 4, '\0');
    std::string out = "glTF";
    word(out, 2);
    word(out, std::uint32_t(12 + 8 + json.size() + 8 + data.size()));
    word(out, std::uint32_t(json.size()));
    out += "JSON" + json;
    word(out, std::uint32_t(data.size()));
    out += std::string("BIN\0", 4) + data;
    return out;
  }

  static std::string base64(const std::string& s) {
    static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < s.size(); i += 3) {
      std::uint32_t v = std::uint32_t(std::uint8_t(s[i])) << 16;
      if (i + 1 < s.size())
        v |= std::uint32_t(std::uint8_t(s[i + 1])) << 8;
      if (i + 2 < s.size())
        v |= std::uint8_t(s[i + 2]);
      out += abc[(v >> 18) & 63];
      out += abc[(v >> 12) & 63];
      out += i + 1 < s.size() ? abc[(v >> 6) & 63] : '=';
      out += i + 2 < s.size() ? abc[v & 63] : '=';
    }
    return out;
  }

private:
  int add(const void* data, std::size_t bytes, nlohmann::json accessor) {
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
    bin.append(static_cast<const char*>(data), bytes);
    accessor["bufferView"] = doc["bufferViews"].size() - 1;
    doc["accessors"].push_back(accessor);
    return int(doc["accessors"].size() - 1);
  }
  static void word(std::string& out, std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    out.append(b, 4);
  }
};

// A PLY of positions (x y z), optional normals and 8-bit colours, and faces.
struct PlyMesh {
  std::vector<float> positions, normals; // 3 per vertex
  std::vector<std::uint8_t> colours;     // 3 per vertex, or empty
  std::vector<std::vector<std::uint32_t>> faces;

  std::string text(bool binary) const {
    const std::size_t n = positions.size() / 3;
    std::string h = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                    " 1.0\nelement vertex " + std::to_string(n) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
    if (!normals.empty())
      h += "property float nx\nproperty float ny\nproperty float nz\n";
    if (!colours.empty())
      h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    h += "element face " + std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    std::string body;
    for (std::size_t v = 0; v < n; ++v) {
      for (int k = 0; k < 3; ++k)
        put_float(body, positions[3 * v + k], binary);
      for (int k = 0; k < 3 && !normals.empty(); ++k)
        put_float(body, normals[3 * v + k], binary);
      for (int k = 0; k < 3 && !colours.empty(); ++k)
        binary ? body.push_back(char(colours[3 * v + k])) : (void)(body += std::to_string(colours[3 * v + k]) + " ");
      if (!binary)
        body += "\n";
    }
    for (const auto& f : faces) {
      binary ? body.push_back(char(f.size())) : (void)(body += std::to_string(f.size()) + " ");
      for (const std::uint32_t i : f) {
        if (binary) {
          char b[4];
          std::memcpy(b, &i, 4);
          body.append(b, 4);
        } else
          body += std::to_string(i) + " ";
      }
      if (!binary)
        body += "\n";
    }
    return h + body;
  }

private:
  static void put_float(std::string& out, float v, bool binary) {
    if (!binary) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.9g ", double(v));
      out += buf;
      return;
    }
    char b[4];
    std::memcpy(b, &v, 4);
    out.append(b, 4);
  }
};

} // namespace clr::test
