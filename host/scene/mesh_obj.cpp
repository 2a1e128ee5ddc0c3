// OBJ/MTL files in, validated clr::ObjData and clr::Mesh out. tinyobjloader
// parses the geometry (with triangulate=false; faces are fan-split here); a
// strict line scanner of our own runs first, because tinyobjloader silently
// accepts bad numbers, out-of-range indices and short faces.
#include "scene/mesh_obj.hpp"

#include "scene/normals.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace clr {
namespace {

namespace fs = std::filesystem;
using Tokens = std::vector<std::string_view>;

std::string line_at(std::size_t line) {
  return "line " + std::to_string(line);
}

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back()))
    s.remove_suffix(1);
  return s;
}

void split(std::string_view line, Tokens& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i]))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]))
      ++i;
    if (i > start)
      out.push_back(line.substr(start, i - start));
  }
}

// Calls fn(line_number, line) for each line; \n, \r\n and a lone \r all end a
// line (tinyobjloader accepts all three, so the scanner must see the same lines).
template <class Fn> void for_each_line(std::string_view text, Fn&& fn) {
  std::size_t number = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find_first_of("\r\n", pos), text.size());
    fn(++number, text.substr(pos, end - pos));
    if (end == text.size())
      break;
    pos = end + 1;
    if (text[end] == '\r' && pos < text.size() && text[pos] == '\n')
      ++pos;
  }
}

// A whole token as a decimal number (an optional leading '+' allowed).
std::optional<double> parse_real(std::string_view tok) {
  if (!tok.empty() && tok.front() == '+')
    tok.remove_prefix(1);
  double v = 0;
  const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (res.ec != std::errc() || res.ptr != tok.data() + tok.size())
    return std::nullopt;
  return v;
}

std::optional<long long> parse_int(std::string_view tok) {
  long long v = 0;
  const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (res.ec != std::errc() || res.ptr != tok.data() + tok.size())
    return std::nullopt;
  return v;
}

std::string read_file(const fs::path& file, const std::string& label) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw SceneError(label, "", "is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw SceneError(label, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw SceneError(label, "", "cannot read file");
  return std::move(text).str();
}

// ---------------------------------------------------------------- MTL

struct MtlState {
  Material m;
  std::size_t line = 0; // of its newmtl
  bool has_ka = false, has_d = false, has_tr = false;
  float tr = 0;
};

class MtlParser {
public:
  explicit MtlParser(std::string label) : label_(std::move(label)) {}

  std::vector<Material> parse(std::string_view text) {
    for_each_line(text, [&](std::size_t n, std::string_view line) {
      line_ = n;
      statement(line);
    });
    finish_material();
    return std::move(done_);
  }

private:
  [[noreturn]] void fail(const std::string& reason) const { throw SceneError(label_, line_at(line_), reason); }
  [[noreturn]] void fail_value(std::string_view key, const std::string& reason) const {
    fail("material " + quote(cur_->m.name) + ": " + std::string(key) + " " + reason);
  }

  void statement(std::string_view line) {
    split(line, tok_);
    if (tok_.empty() || tok_[0].front() == '#')
      return;
    const std::string_view key = tok_[0];
    if (key == "newmtl")
      return begin_material(trim(trim(line).substr(6)));
    const bool known =
        key == "Ka" || key == "Kd" || key == "Ks" || key == "Ke" || key == "Ns" || key == "d" || key == "Tr";
    if (!known)
      return; // illum, Ni, Tf, map_*, ...: not part of the contract, ignored
    if (!cur_)
      fail(quote(key) + " before any 'newmtl'");
    if (key == "Ns")
      cur_->m.ns = number(key, 1, 0.0, HUGE_VAL);
    else if (key == "d")
      set_dissolve();
    else if (key == "Tr")
      set_tr();
    else
      colour(key);
  }

  void begin_material(std::string_view name) {
    finish_material();
    const std::string n(name);
    if (!names_.insert(n).second)
      fail("material " + quote(n) + " is defined twice");
    cur_.emplace();
    cur_->m.name = n;
    cur_->line = line_;
  }

  void finish_material() {
    if (!cur_)
      return;
    Material& m = cur_->m;
    if (!cur_->has_ka)
      m.ka = m.kd; // the contract: ka defaults to kd
    if (!cur_->has_d && cur_->has_tr)
      m.alpha = 1.0f - cur_->tr;
    done_.push_back(m);
    cur_.reset();
  }

  // The value at token `index`, checked to lie in [lo, hi].
  float number(std::string_view key, std::size_t index, double lo, double hi) const {
    if (tok_.size() <= index)
      fail_value(key, "needs a number");
    const auto v = parse_real(tok_[index]);
    if (!v)
      fail_value(key, quote(tok_[index]) + " is not a number");
    if (!std::isfinite(*v) || *v < lo || *v > hi)
      fail_value(key, format_number(*v) + " is out of range " +
                          (hi == HUGE_VAL ? ">= " + format_number(lo)
                                          : "[" + format_number(lo) + ", " + format_number(hi) + "]"));
    if (tok_.size() > index + 1)
      fail_value(key, "has extra values after " + std::string(tok_[index]));
    return static_cast<float>(*v);
  }

  void colour(std::string_view key) {
    if (tok_.size() >= 2 && (tok_[1] == "spectral" || tok_[1] == "xyz"))
      fail_value(key, "'" + std::string(tok_[1]) + "' colours are not supported (use r g b)");
    if (tok_.size() != 2 && tok_.size() != 4)
      fail_value(key, "needs 1 or 3 numbers, got " + std::to_string(tok_.size() - 1));
    glm::vec3 c;
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = tok_.size() == 2 ? 1 : 1 + k;
      const auto v = parse_real(tok_[i]);
      if (!v)
        fail_value(key, quote(tok_[i]) + " is not a number");
      if (!std::isfinite(*v) || *v < 0 || *v > 1)
        fail_value(key, format_number(*v) + " is out of range [0, 1]");
      c[k] = static_cast<float>(*v);
    }
    Material& m = cur_->m;
    (key == "Ka" ? m.ka : key == "Kd" ? m.kd : key == "Ks" ? m.ks : m.ke) = c;
    if (key == "Ka")
      cur_->has_ka = true;
  }

  void set_dissolve() {
    // "d -halo f" is a view-dependent variant; the factor is what we keep.
    const std::size_t index = tok_.size() > 1 && tok_[1] == "-halo" ? 2 : 1;
    cur_->m.alpha = number("d", index, 0.0, 1.0);
    cur_->has_d = true; // d wins over Tr whatever their order (as tinyobjloader does)
  }

  void set_tr() {
    cur_->tr = number("Tr", 1, 0.0, 1.0);
    cur_->has_tr = true;
  }

  std::string label_;
  std::size_t line_ = 0;
  Tokens tok_;
  std::optional<MtlState> cur_;
  std::set<std::string> names_;
  std::vector<Material> done_;
};

// ---------------------------------------------------------------- OBJ scan

// Per index kind (v, vt, vn): how many are defined so far. OBJ indices refer
// to elements defined before the face (relative ones by definition).
struct IndexKind {
  const char* name;
  std::size_t count = 0;
};

class ObjScanner {
public:
  explicit ObjScanner(std::string label) : label_(std::move(label)) {}

  void scan(std::string_view text) {
    for_each_line(text, [&](std::size_t n, std::string_view line) {
      line_ = n;
      statement(line);
    });
    if (face_sizes.empty())
      throw SceneError(label_, "", "contains no faces");
  }

  std::size_t positions() const { return v_.count; }
  std::size_t normals() const { return vn_.count; }

  std::vector<std::uint32_t> face_sizes;
  std::vector<std::uint32_t> face_material; // index into usemtl_names, or no_usemtl
  std::vector<std::string> usemtl_names;
  std::vector<std::pair<std::size_t, std::string>> mtllibs; // (line, rest of line)
  std::size_t first_line_without_normal = 0;
  static constexpr std::uint32_t no_usemtl = UINT32_MAX;

private:
  [[noreturn]] void fail(const std::string& reason) const { throw SceneError(label_, line_at(line_), reason); }

  void statement(std::string_view line) {
    split(line, tok_);
    if (tok_.empty())
      return;
    const std::string_view key = tok_[0];
    if (key == "v")
      coordinates("v", 3, 7, v_);
    else if (key == "vn")
      coordinates("vn", 3, 3, vn_);
    else if (key == "vt")
      ++vt_.count; // texture coordinates are ignored; only their count matters
    else if (key == "f")
      face();
    else if (key == "usemtl")
      use_material(trim(trim(line).substr(6)));
    else if (key == "mtllib")
      mtllibs.emplace_back(line_, std::string(trim(trim(line).substr(6))));
    // Everything else (o, g, s, l, p, comments, free-form geometry) is ignored.
  }

  // `v x y z [w | r g b]` or `vn x y z`: every value a finite float.
  void coordinates(const char* key, std::size_t min, std::size_t max, IndexKind& kind) {
    const std::size_t n = tok_.size() - 1;
    if (n < min || n > max)
      fail(quote(key) + " needs " +
           (min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max)) + " numbers, got " +
           std::to_string(n));
    for (std::size_t i = 1; i <= n; ++i) {
      const auto v = parse_real(tok_[i]);
      if (!v)
        fail(quote(key) + " value " + quote(tok_[i]) + " is not a number");
      if (!std::isfinite(*v) || std::abs(*v) > FLT_MAX)
        fail(quote(key) + " value " + quote(tok_[i]) + " is not a finite float");
    }
    ++kind.count;
  }

  void face() {
    const std::size_t n = tok_.size() - 1;
    if (n < 3)
      fail("face has " + std::to_string(n) + " vertices (a face needs at least 3)");
    if (n > UINT32_MAX / 4)
      fail("face has too many vertices");
    for (std::size_t i = 1; i <= n; ++i)
      corner(tok_[i]);
    face_sizes.push_back(static_cast<std::uint32_t>(n));
    face_material.push_back(current_material_);
  }

  // One face corner: v, v/vt, v//vn or v/vt/vn.
  void corner(std::string_view tok) {
    const auto slashes = std::count(tok.begin(), tok.end(), '/');
    const std::size_t s1 = tok.find('/'), s2 = tok.rfind('/');
    const bool malformed = slashes > 2 || s1 == 0 || (slashes >= 1 && s2 + 1 == tok.size());
    if (malformed)
      fail("face vertex " + quote(tok) + " is malformed (expected v, v/vt, v//vn or v/vt/vn)");
    reference(tok.substr(0, s1), v_, tok);
    if (slashes == 0)
      return note_missing_normal();
    const std::string_view vt = tok.substr(s1 + 1, slashes == 2 ? s2 - s1 - 1 : std::string_view::npos);
    if (!vt.empty())
      reference(vt, vt_, tok);
    if (slashes == 1)
      return note_missing_normal();
    reference(tok.substr(s2 + 1), vn_, tok);
  }

  void reference(std::string_view index, IndexKind& kind, std::string_view tok) {
    const auto i = parse_int(index);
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
  }

  void note_missing_normal() {
    if (first_line_without_normal == 0)
      first_line_without_normal = line_;
  }

  void use_material(std::string_view name) {
    const std::string n(name);
    const auto it = std::find(usemtl_names.begin(), usemtl_names.end(), n);
    current_material_ = static_cast<std::uint32_t>(it - usemtl_names.begin());
    if (it == usemtl_names.end())
      usemtl_names.push_back(n);
  }

  std::string label_;
  std::size_t line_ = 0;
  Tokens tok_;
  IndexKind v_{"vertex"}, vt_{"texture coordinate"}, vn_{"normal"};
  std::uint32_t current_material_ = no_usemtl;
};

// ---------------------------------------------------------------- OBJ assembly

std::string child_label(const std::string& obj_label, const std::string& name) {
  return (fs::path(obj_label).parent_path() / name).lexically_normal().generic_string();
}

// The MTL file names of one `mtllib` statement: the whole rest of the line when
// that names a file (names with spaces), else its blank-separated words.
std::vector<std::string> mtllib_names(const fs::path& dir, const std::string& rest) {
  std::error_code ec;
  if (rest.empty() || fs::is_regular_file(dir / rest, ec))
    return rest.empty() ? std::vector<std::string>{} : std::vector<std::string>{rest};
  Tokens words;
  split(rest, words);
  return {words.begin(), words.end()};
}

// Loads every MTL the OBJ names (each file once) into obj.materials.
void load_materials(const ObjScanner& scan, const fs::path& file, ObjData& obj) {
  std::set<fs::path> loaded;
  std::map<std::string, std::string> defined_in; // material name -> MTL label
  for (const auto& [line, rest] : scan.mtllibs) {
    for (const std::string& name : mtllib_names(file.parent_path(), rest)) {
      const fs::path path = (file.parent_path() / name).lexically_normal();
      const std::string label = child_label(obj.label, name);
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        throw SceneError(obj.label, line_at(line), "mtllib file " + quote(label) + " not found");
      if (!loaded.insert(path).second)
        continue;
      obj.mtl_files.push_back(path);
      for (Material& m : load_mtl(path, label)) {
        const auto [it, added] = defined_in.emplace(m.name, label);
        if (!added)
          throw SceneError(obj.label, line_at(line),
                           "material " + quote(m.name) + " is defined in both " + quote(it->second) + " and " +
                               quote(label));
        m.name = obj.label + ":" + m.name;
        obj.materials.push_back(std::move(m));
      }
    }
  }
}

// usemtl name index -> index into obj.materials (or default_material).
std::vector<std::uint32_t> resolve_usemtl(const ObjScanner& scan, ObjData& obj) {
  std::vector<std::uint32_t> index;
  for (const std::string& name : scan.usemtl_names) {
    const std::string full = obj.label + ":" + name;
    std::uint32_t found = ObjData::default_material;
    for (std::size_t i = 0; i < obj.materials.size(); ++i)
      if (obj.materials[i].name == full)
        found = static_cast<std::uint32_t>(i);
    if (found == ObjData::default_material && !name.empty())
      obj.unknown_materials.push_back(name);
    index.push_back(found);
  }
  return index;
}

struct TinyObj {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
};

TinyObj run_tinyobjloader(const std::string& text, const std::string& label) {
  TinyObj t;
  std::vector<tinyobj::material_t> unused; // MTL files are read by MtlParser
  std::string warn, err;
  std::istringstream in(text);
  if (!tinyobj::LoadObj(&t.attrib, &t.shapes, &unused, &warn, &err, &in, nullptr,
                        /*triangulate=*/false, /*default_vcols_fallback=*/false)) {
    std::string first = err.substr(0, err.find('\n'));
    throw SceneError(label, "", "tinyobjloader: " + (first.empty() ? "parse failed" : first));
  }
  return t;
}

// Faces in tinyobjloader's output, in file order (shapes keep file order). The
// corner counts come from the scanner: tinyobjloader stores them as unsigned
// char, which wraps for faces of more than 255 corners.
void assemble(const TinyObj& t, const ObjScanner& scan, const std::vector<std::uint32_t>& usemtl, ObjData& obj) {
  std::vector<const tinyobj::index_t*> corners;
  std::size_t total_faces = 0;
  for (const tinyobj::shape_t& s : t.shapes) {
    total_faces += s.mesh.num_face_vertices.size();
    for (const tinyobj::index_t& i : s.mesh.indices)
      corners.push_back(&i);
  }
  std::size_t expected = 0;
  for (const std::uint32_t n : scan.face_sizes)
    expected += n;
  if (total_faces != scan.face_sizes.size() || corners.size() != expected ||
      t.attrib.vertices.size() != 3 * scan.positions() || t.attrib.normals.size() != 3 * scan.normals())
    throw SceneError(obj.label, "", "tinyobjloader and the validating scanner disagree on this file");

  std::size_t next = 0;
  for (std::size_t f = 0; f < scan.face_sizes.size(); ++f) {
    std::vector<ObjCorner> face(scan.face_sizes[f]);
    for (ObjCorner& c : face) {
      const tinyobj::index_t& i = *corners[next++];
      if (i.vertex_index < 0 || static_cast<std::size_t>(i.vertex_index) >= scan.positions() ||
          i.normal_index >= static_cast<int>(scan.normals()))
        throw SceneError(obj.label, "", "face index out of range after parsing");
      c.v = static_cast<std::uint32_t>(i.vertex_index);
      c.vn = i.normal_index < 0 ? ObjData::no_normal : static_cast<std::uint32_t>(i.normal_index);
    }
    const std::uint32_t m = scan.face_material[f];
    const std::uint32_t material = m == ObjScanner::no_usemtl ? ObjData::default_material : usemtl[m];
    for (std::size_t k = 1; k + 1 < face.size(); ++k) { // the contract's fan (0, k, k+1)
      obj.triangles.push_back({face[0], face[k], face[k + 1]});
      obj.tri_material.push_back(material);
    }
  }
  for (std::size_t i = 0; i < scan.positions(); ++i)
    obj.positions.emplace_back(t.attrib.vertices[3 * i], t.attrib.vertices[3 * i + 1], t.attrib.vertices[3 * i + 2]);
  for (std::size_t i = 0; i < scan.normals(); ++i)
    obj.normals.emplace_back(t.attrib.normals[3 * i], t.attrib.normals[3 * i + 1], t.attrib.normals[3 * i + 2]);
}

// ---------------------------------------------------------------- Mesh building

glm::vec3 renormalised(const glm::vec3& n) {
  const glm::dvec3 d(n);
  const double len = glm::length(d);
  return len > 0 && std::isfinite(len) ? glm::vec3(d / len) : glm::vec3(0.0f);
}

Mesh file_normal_mesh(const ObjData& obj) {
  Mesh mesh;
  std::unordered_map<std::uint64_t, std::uint32_t> vertex_of;
  auto vertex = [&](const ObjCorner& c) {
    const std::uint64_t key = (std::uint64_t(c.v) << 32) | c.vn;
    const auto [it, added] = vertex_of.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
    if (added) {
      mesh.positions.push_back(obj.positions[c.v]);
      mesh.normals.push_back(renormalised(obj.normals[c.vn]));
    }
    return it->second;
  };
  for (const auto& t : obj.triangles) {
    const std::uint32_t a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    mesh.triangles.emplace_back(a, b, c);
  }
  return mesh;
}

Mesh computed_normal_mesh(const ObjData& obj, NormalWeighting weighting) {
  Mesh mesh;
  mesh.positions = obj.positions;
  for (const auto& t : obj.triangles)
    mesh.triangles.emplace_back(t[0].v, t[1].v, t[2].v);
  mesh.normals = compute_vertex_normals(mesh.positions, mesh.triangles, weighting);
  return mesh;
}

} // namespace

std::vector<Material> load_mtl(const fs::path& file, const std::string& label) {
  return MtlParser(label).parse(read_file(file, label));
}

ObjData load_obj(const fs::path& file, const std::string& label) {
  const std::string text = read_file(file, label);
  ObjScanner scan(label);
  scan.scan(text);
  ObjData obj;
  obj.label = label;
  obj.faces = scan.face_sizes.size();
  obj.first_line_without_normal = scan.first_line_without_normal;
  load_materials(scan, file, obj);
  const std::vector<std::uint32_t> usemtl = resolve_usemtl(scan, obj);
  assemble(run_tinyobjloader(text, label), scan, usemtl, obj);
  return obj;
}

Mesh build_mesh(const ObjData& obj, NormalSource normals) {
  if (normals == NormalSource::mesh && !obj.all_corners_have_normals())
    throw SceneError(obj.label, line_at(obj.first_line_without_normal),
                     "face corner without a normal (vn), but \"normals\": \"mesh\" needs one on every corner");
  const bool from_file =
      normals == NormalSource::mesh || (normals == NormalSource::file_or_area && obj.all_corners_have_normals());
  Mesh mesh = from_file ? file_normal_mesh(obj)
                        : computed_normal_mesh(obj, normals == NormalSource::file_or_area ? NormalWeighting::area
                                                                                          : weighting_of(normals));
  mesh.source = obj.label;
  mesh.tri_material = obj.tri_material;
  return mesh;
}

} // namespace clr
