// OBJ text in, MeshData out, in one pass: a strict line scanner checks every
// statement it uses (numbers that fit a float, indices that refer to elements
// defined before the face, faces of at least 3 corners) and keeps the values.
// No OBJ library is used: tinyobjloader, used before, silently accepts bad
// numbers, out-of-range indices and short faces, so its output had to be
// cross-checked by a scan like this one, which is then all that is needed.
#include "scene/mesh_obj.hpp"

#include "scene/input_file.hpp"
#include "scene/line_text.hpp"
#include "scene/mesh_mtl.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <map>
#include <set>

namespace clr {
namespace {

namespace fs = std::filesystem;
namespace lt = line_text;

// Per index kind (v, vt, vn): how many are defined so far. OBJ indices refer
// to elements defined before the face (relative ones by definition).
struct IndexKind {
  const char* name;
  std::size_t count = 0;
};

class ObjScanner {
public:
  explicit ObjScanner(MeshData& out) : out_(out) {}

  void scan(std::string_view text) {
    lt::for_each_line(text, [&](std::size_t n, std::string_view line) {
      line_ = n;
      statement(line);
    });
    if (out_.faces == 0)
      throw SceneError(out_.label, "", "contains no faces");
  }

  std::vector<std::uint32_t> tri_usemtl;                    // per triangle: index into usemtl_names, or kNoUsemtl
  std::vector<std::string> usemtl_names;                    // in order of first use
  std::vector<std::pair<std::size_t, std::string>> mtllibs; // (line, rest of line)
  static constexpr std::uint32_t kNoUsemtl = UINT32_MAX;

private:
  [[noreturn]] void fail(const std::string& reason) const { throw SceneError(out_.label, lt::line_at(line_), reason); }

  void statement(std::string_view line) {
    lt::split(line, tok_);
    if (tok_.empty())
      return;
    const std::string_view key = tok_[0];
    if (key == "v")
      out_.positions.push_back(coordinates("v", 3, 7, v_));
    else if (key == "vn")
      out_.normals.push_back(coordinates("vn", 3, 3, vn_));
    else if (key == "vt")
      out_.texcoords.push_back(glm::vec2(coordinates("vt", 1, 3, vt_))); // u, v; w ignored
    else if (key == "f")
      face();
    else if (key == "usemtl")
      use_material(lt::rest_after_keyword(line, key));
    else if (key == "mtllib")
      mtllibs.emplace_back(line_, std::string(lt::rest_after_keyword(line, key)));
    // Everything else (o, g, s, l, p, comments, free-form geometry) is ignored.
  }

  // `v x y z [w | r g b]` or `vn x y z`: every value a finite float; x y z kept.
  glm::vec3 coordinates(const char* key, std::size_t min, std::size_t max, IndexKind& kind) {
    const std::size_t n = tok_.size() - 1;
    if (n < min || n > max)
      fail(quote(key) + " needs " +
           (min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max)) + " numbers, got " +
           std::to_string(n));
    glm::vec3 xyz(0.0f);
    for (std::size_t i = 1; i <= n; ++i) {
      const auto v = lt::parse_real(tok_[i]);
      if (!v)
        fail(quote(key) + " value " + quote(tok_[i]) + " is not a number");
      if (!std::isfinite(*v) || std::abs(*v) > FLT_MAX)
        fail(quote(key) + " value " + quote(tok_[i]) + " is not a finite float");
      if (i <= 3)
        xyz[static_cast<int>(i - 1)] = static_cast<float>(*v);
    }
    ++kind.count;
    return xyz;
  }

  void face() {
    const std::size_t n = tok_.size() - 1;
    if (n < 3)
      fail("face has " + std::to_string(n) + " vertices (a face needs at least 3)");
    corners_.clear();
    for (std::size_t i = 1; i <= n; ++i)
      corners_.push_back(corner(tok_[i]));
    for (std::size_t k = 1; k + 1 < n; ++k) { // the contract's fan (0, k, k+1)
      out_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
      tri_usemtl.push_back(current_material_);
    }
    ++out_.faces;
  }

  // One face corner: v, v/vt, v//vn or v/vt/vn.
  MeshCorner corner(std::string_view tok) {
    const auto slashes = std::count(tok.begin(), tok.end(), '/');
    const std::size_t s1 = tok.find('/'), s2 = tok.rfind('/');
    const bool malformed = slashes > 2 || s1 == 0 || (slashes >= 1 && s2 + 1 == tok.size());
    if (malformed)
      fail("face vertex " + quote(tok) + " is malformed (expected v, v/vt, v//vn or v/vt/vn)");
    MeshCorner c;
    c.v = reference(tok.substr(0, s1), v_, tok);
    c.vn = MeshData::kNoNormal;
    if (slashes == 0)
      return note_missing_normal(c);
    const std::string_view vt = tok.substr(s1 + 1, slashes == 2 ? s2 - s1 - 1 : std::string_view::npos);
    if (!vt.empty())
      c.vt = reference(vt, vt_, tok);
    if (slashes == 1)
      return note_missing_normal(c);
    c.vn = reference(tok.substr(s2 + 1), vn_, tok);
    return c;
  }

  // The 0-based index an OBJ index (1-based, or negative: relative) refers to.
  std::uint32_t reference(std::string_view index, const IndexKind& kind, std::string_view tok) const {
    const auto i = lt::parse_int(index);
    if (!i)
      fail("face vertex " + quote(tok) + ": " + quote(index) + " is not an integer index");
    if (*i == 0)
      fail("face vertex " + quote(tok) + ": index 0 is invalid (OBJ indices start at 1)");
    const long long count = static_cast<long long>(kind.count);
    if (*i < 0 && -*i > count)
      fail("face vertex " + quote(tok) + ": relative " + kind.name + " index " + std::to_string(*i) +
           " reaches before the first (" + std::to_string(kind.count) + " defined so far)");
    if (*i > count)
      fail("face refers to " + std::string(kind.name) + " " + std::to_string(*i) + " but only " +
           std::to_string(kind.count) + " are defined before it");
    if (count > static_cast<long long>(UINT32_MAX - 1))
      fail(std::string("more than 2^32 - 1 of ") + kind.name + " elements");
    return static_cast<std::uint32_t>(*i < 0 ? count + *i : *i - 1);
  }

  MeshCorner note_missing_normal(const MeshCorner& c) {
    if (out_.first_corner_without_normal.empty())
      out_.first_corner_without_normal = lt::line_at(line_);
    return c;
  }

  void use_material(std::string_view name) {
    const std::string n(name);
    const auto it = std::find(usemtl_names.begin(), usemtl_names.end(), n);
    current_material_ = static_cast<std::uint32_t>(it - usemtl_names.begin());
    if (it == usemtl_names.end())
      usemtl_names.push_back(n);
  }

  MeshData& out_;
  std::size_t line_ = 0;
  lt::Words tok_;
  std::vector<MeshCorner> corners_;
  IndexKind v_{"vertex"}, vt_{"texture coordinate"}, vn_{"normal"};
  std::uint32_t current_material_ = kNoUsemtl;
};

std::string child_label(const std::string& obj_label, const std::string& name) {
  return (fs::path(obj_label).parent_path() / name).lexically_normal().generic_string();
}

// The MTL file names of one `mtllib` statement: the whole rest of the line when
// that names a file (names with spaces), else its blank-separated words.
std::vector<std::string> mtllib_names(const fs::path& dir, const std::string& rest) {
  std::error_code ec;
  if (rest.empty() || fs::is_regular_file(dir / rest, ec))
    return rest.empty() ? std::vector<std::string>{} : std::vector<std::string>{rest};
  lt::Words words;
  lt::split(rest, words);
  return {words.begin(), words.end()};
}

std::vector<Material> read_mtllib(const fs::path& path, const std::string& label, MeshData& obj, std::size_t line,
                                  const ReadLimits& limits) {
  try {
    return load_mtl(path, label, limits, &obj.warnings);
  } catch (const InputFileError& e) { // named where the OBJ names it
    throw SceneError(obj.label, lt::line_at(line), "mtllib " + quote(label) + ": " + e.reason());
  }
}

// Loads every MTL the OBJ names (each file once) into obj.materials.
void load_materials(const ObjScanner& scan, const fs::path& dir, MeshData& obj, const ReadLimits& limits) {
  std::set<fs::path> loaded;
  std::map<std::string, std::string> defined_in; // material name -> MTL label
  for (const auto& [line, rest] : scan.mtllibs) {
    for (const std::string& name : mtllib_names(dir, rest)) {
      const fs::path path = (dir / name).lexically_normal();
      if (!loaded.insert(path).second)
        continue;
      const std::string label = child_label(obj.label, name);
      obj.material_files.push_back(path);
      for (Material& m : read_mtllib(path, label, obj, line, limits)) {
        const auto [it, added] = defined_in.emplace(m.name, label);
        if (!added)
          throw SceneError(obj.label, lt::line_at(line),
                           "material " + quote(m.name) + " is defined in both " + quote(it->second) + " and " +
                               quote(label));
        m.name = obj.label + ":" + m.name;
        for (const auto* map : {&m.maps.kd, &m.maps.ks, &m.maps.ke, &m.maps.d})
          if (*map)
            obj.material_files.push_back((*map)->source);
        obj.materials.push_back(std::move(m));
      }
    }
  }
}

// Per triangle: its usemtl name resolved to an index into obj.materials (or
// kDefaultMaterial, the name then listed in obj.unknown_materials).
void resolve_usemtl(const ObjScanner& scan, MeshData& obj) {
  std::vector<std::uint32_t> index;
  for (const std::string& name : scan.usemtl_names) {
    const std::string full = obj.label + ":" + name;
    std::uint32_t found = MeshData::kDefaultMaterial;
    for (std::size_t i = 0; i < obj.materials.size(); ++i)
      if (obj.materials[i].name == full)
        found = static_cast<std::uint32_t>(i);
    if (found == MeshData::kDefaultMaterial && !name.empty())
      obj.unknown_materials.push_back(name);
    index.push_back(found);
  }
  obj.tri_material.reserve(scan.tri_usemtl.size());
  for (const std::uint32_t m : scan.tri_usemtl)
    obj.tri_material.push_back(m == ObjScanner::kNoUsemtl ? MeshData::kDefaultMaterial : index[m]);
}

} // namespace

MeshData parse_obj(std::string_view text, const fs::path& dir, const std::string& label, const ReadLimits& limits) {
  MeshData obj;
  obj.label = label;
  ObjScanner scan(obj);
  scan.scan(text);
  load_materials(scan, dir, obj, limits);
  resolve_usemtl(scan, obj);
  return obj;
}

MeshData load_obj(const fs::path& file, const std::string& label, const ReadLimits& limits) {
  return parse_obj(read_input_file(file, label, InputKind::mesh, limits), file.parent_path(), label, limits);
}

} // namespace clr
