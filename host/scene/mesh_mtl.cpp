// MTL files: a line scanner that checks every statement it uses and keeps
// its values (the one MTL parser; the OBJ loader calls it for each mtllib).
#include "scene/mesh_mtl.hpp"

#include "scene/input_file.hpp"
#include "scene/line_text.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_keys.hpp"
#include "scene/scene_text.hpp"
#include "scene/texture_load.hpp"

#include <cmath>
#include <optional>
#include <set>

namespace clr {
namespace {

namespace lt = line_text;

// The range of an MTL statement: that of the scene material key it sets
// (scene_keys.hpp), so MTL and scene materials accept the same values.
const json_reader::Range& range_of(std::string_view mtl_key) {
  const std::string_view key = mtl_key == "Ka"   ? "ka"
                               : mtl_key == "Kd" ? "kd"
                               : mtl_key == "Ks" ? "ks"
                               : mtl_key == "Ke" ? "ke"
                               : mtl_key == "Ns" ? "ns"
                                                 : "alpha"; // d, Tr
  return scene_keys::find_key(scene_keys::material, key).range;
}

struct MtlState {
  Material m;
  std::size_t line = 0; // of its newmtl
  bool has_ka = false, has_d = false, has_tr = false;
  float tr = 0;
};

class MtlParser {
public:
  MtlParser(std::string label, std::filesystem::path dir, std::vector<std::string>* warnings)
      : label_(std::move(label)), dir_(std::move(dir)), warnings_(warnings) {}

  std::vector<Material> parse(std::string_view text) {
    lt::for_each_line(text, [&](std::size_t n, std::string_view line) {
      line_ = n;
      statement(line);
    });
    finish_material();
    return std::move(done_);
  }

private:
  [[noreturn]] void fail(const std::string& reason) const { throw SceneError(label_, lt::line_at(line_), reason); }
  [[noreturn]] void fail_value(std::string_view key, const std::string& reason) const {
    fail("material " + quote(cur_->m.name) + ": " + std::string(key) + " " + reason);
  }

  void statement(std::string_view line) {
    lt::split(line, tok_);
    if (tok_.empty() || tok_[0].front() == '#')
      return;
    const std::string_view key = tok_[0];
    if (key == "newmtl")
      return begin_material(lt::rest_after_keyword(line, key));
    const bool map = key == "map_Kd" || key == "map_Ks" || key == "map_Ke" || key == "map_d";
    const bool known =
        map || key == "Ka" || key == "Kd" || key == "Ks" || key == "Ke" || key == "Ns" || key == "d" || key == "Tr";
    if (!known)
      return; // illum, Ni, Tf, map_Bump, ...: not part of the contract, ignored
    if (!cur_)
      fail(quote(key) + " before any 'newmtl'");
    if (map)
      return texture_map(key);
    if (key == "Ns")
      cur_->m.ns = number(key, 1);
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

  // The value at token `index`, checked against the key's range.
  float value(std::string_view key, std::size_t index) const {
    const auto v = lt::parse_real(tok_[index]);
    if (!v)
      fail_value(key, quote(tok_[index]) + " is not a number");
    if (const std::string why = range_of(key).violation(*v); !why.empty())
      fail_value(key, why);
    return static_cast<float>(*v);
  }

  // The single number of a statement, at token `index`.
  float number(std::string_view key, std::size_t index) const {
    if (tok_.size() <= index)
      fail_value(key, "needs a number");
    const float v = value(key, index);
    if (tok_.size() > index + 1)
      fail_value(key, "has extra values after " + std::string(tok_[index]));
    return v;
  }

  void colour(std::string_view key) {
    if (tok_.size() >= 2 && (tok_[1] == "spectral" || tok_[1] == "xyz"))
      fail_value(key, "'" + std::string(tok_[1]) + "' colours are not supported (use r g b)");
    if (tok_.size() != 2 && tok_.size() != 4)
      fail_value(key, "needs 1 or 3 numbers, got " + std::to_string(tok_.size() - 1));
    glm::vec3 c;
    for (int k = 0; k < 3; ++k)
      c[k] = value(key, tok_.size() == 2 ? 1 : 1 + static_cast<std::size_t>(k));
    Material& m = cur_->m;
    (key == "Ka" ? m.ka : key == "Kd" ? m.kd : key == "Ks" ? m.ks : m.ke) = c;
    if (key == "Ka")
      cur_->has_ka = true;
  }

  void set_dissolve() {
    // "d -halo f" is a view-dependent variant; the factor is what we keep.
    const std::size_t index = tok_.size() > 1 && tok_[1] == "-halo" ? 2 : 1;
    cur_->m.alpha = number("d", index);
    cur_->has_d = true; // d wins over Tr whatever their order
  }

  // `map_Kd [-clamp on|off] file`: the file relative to the MTL file; -clamp on
  // makes the material's wrap mode clamp (the other options are refused).
  void texture_map(std::string_view key) {
    std::size_t i = 1;
    while (i < tok_.size() && tok_[i].front() == '-') {
      if (tok_[i] != "-clamp" || i + 1 >= tok_.size() || (tok_[i + 1] != "on" && tok_[i + 1] != "off"))
        fail_value(key, "option " + quote(tok_[i]) + " is not supported (only -clamp on|off)");
      if (tok_[i + 1] == "on")
        cur_->m.maps.wrap = TextureWrap::clamp;
      i += 2;
    }
    if (i >= tok_.size())
      fail_value(key, "needs a file name");
    std::string name(tok_[i]);
    for (std::size_t k = i + 1; k < tok_.size(); ++k)
      name += " " + std::string(tok_[k]); // a file name with blanks
    const std::filesystem::path written = texture_path(name);
    const std::filesystem::path path = written.is_absolute() ? written : dir_ / written;
    const TextureRole role = key == "map_d" ? TextureRole::coverage : TextureRole::colour;
    std::shared_ptr<const TextureImage> image;
    try {
      image = load_texture(path, role, label_, lt::line_at(line_));
    } catch (const SceneError& e) {
      if (!warnings_)
        throw;
      warnings_->push_back(std::string(e.what()) + "; material " + quote(cur_->m.name) + " renders without it");
      return;
    }
    MaterialMaps& maps = cur_->m.maps;
    (key == "map_Kd" ? maps.kd : key == "map_Ks" ? maps.ks : key == "map_Ke" ? maps.ke : maps.d) = std::move(image);
  }

  void set_tr() {
    cur_->tr = number("Tr", 1);
    cur_->has_tr = true;
  }

  std::string label_;
  std::filesystem::path dir_;
  std::vector<std::string>* warnings_; // a texture that fails to load: a warning here, or (null) an error
  std::size_t line_ = 0;
  lt::Words tok_;
  std::optional<MtlState> cur_;
  std::set<std::string> names_;
  std::vector<Material> done_;
};

} // namespace

std::vector<Material> parse_mtl(std::string_view text, const std::string& label, const std::filesystem::path& dir,
                                std::vector<std::string>* warnings) {
  return MtlParser(label, dir, warnings).parse(text);
}

std::vector<Material> load_mtl(const std::filesystem::path& file, const std::string& label, const ReadLimits& limits,
                               std::vector<std::string>* warnings) {
  return parse_mtl(read_input_file(file, label, InputKind::material, limits), label, file.parent_path(), warnings);
}

} // namespace clr
