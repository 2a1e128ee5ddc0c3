// assimp's aiScene in, ModelFile out. assimp parses and validates the file
// (aiProcess_ValidateDataStructure; no other post-processing, so the
// triangles are the file's and quads of a PLY are split as the fan
// (0, i, i+1) like OBJ faces); this file checks what assimp lets through
// (indices past the vertex count, non-finite values) and maps the materials,
// lights and cameras onto the contract's (docs/scene-format-extensions.md,
// "Model files"). Every file assimp opens goes through read_input_bytes.
#include "scene/mesh_assimp.hpp"
#include "image/message_text.hpp"

#include "scene/input_file.hpp"
#include "scene/mesh_assimp_io.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_text.hpp"
#include "scene/texture_load.hpp"

#include <assimp/GltfMaterial.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

namespace clr {
namespace {

namespace fs = std::filesystem;

// PLY vertex colours become per-triangle materials; past this many distinct
// colours they are quantised more coarsely (docs/scene-format-extensions.md).
constexpr std::size_t kMaxColourMaterials = 4096;
// Instances multiply triangles: a flattened model larger than this is refused
// before it is built.
constexpr std::size_t kMaxFlattenedTriangles = std::size_t(1) << 28;

glm::dmat4 to_glm(const aiMatrix4x4& m) {
  glm::dmat4 g(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      g[c][r] = m[r][c]; // assimp is row-major, GLM column-major
  return g;
}

glm::dvec3 to_glm(const aiVector3D& v) {
  return {v.x, v.y, v.z};
}

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

class ModelReader {
public:
  ModelReader(const aiScene& scene, const std::string& label, fs::path dir, bool ply)
      : s_(scene), ply_(ply), dir_(std::move(dir)) {
    out_.label = label;
  }

  ModelFile read() {
    for (unsigned i = 0; i < s_.mNumMaterials; ++i)
      materials_.push_back(material(*s_.mMaterials[i], i));
    for (unsigned i = 0; i < s_.mNumMeshes; ++i)
      out_.meshes.push_back(mesh(*s_.mMeshes[i], i));
    walk_nodes();
    for (unsigned i = 0; i < s_.mNumLights; ++i)
      light(*s_.mLights[i]);
    for (unsigned i = 0; i < s_.mNumCameras; ++i)
      camera(*s_.mCameras[i], i);
    for (const std::string& used : used_textures_)
      textures_.erase(used);
    if (!textures_.empty())
      out_.warnings.push_back(out_.label + ": its materials name " + std::to_string(textures_.size()) +
                              " texture map(s) clraster does not sample (embedded, or not a base colour or "
                              "emissive map); their factors apply alone");
    out_.files.insert(out_.files.end(), texture_files_.begin(), texture_files_.end());
    if (out_.instances.empty())
      fail("", "its scene has no node with a mesh (nothing to render)");
    return std::move(out_);
  }

private:
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw SceneError(out_.label, where, reason);
  }

  static std::string mesh_name(const aiMesh& m, unsigned index) {
    std::string out = "mesh " + std::to_string(index);
    return m.mName.length > 0 ? out + " " + quote(m.mName.C_Str()) : out;
  }

  MeshData mesh(const aiMesh& m, unsigned index) {
    const std::string where = mesh_name(m, index);
    if (m.mPrimitiveTypes & (aiPrimitiveType_POINT | aiPrimitiveType_LINE))
      fail(where, "has point or line primitives (glTF mode POINTS, LINES, LINE_LOOP or LINE_STRIP; a PLY point "
                  "cloud); only triangles are rendered");
    MeshData d;
    d.label = out_.label;
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      if (!finite(m.mVertices[v]))
        fail(where, "vertex " + std::to_string(v) + " has a non-finite position");
      d.positions.emplace_back(m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z);
      if (m.HasNormals()) {
        if (!finite(m.mNormals[v]))
          fail(where, "vertex " + std::to_string(v) + " has a non-finite normal");
        d.normals.emplace_back(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z);
      }
      if (m.HasTextureCoords(0)) {
        if (!finite(m.mTextureCoords[0][v]))
          fail(where, "vertex " + std::to_string(v) + " has non-finite texture coordinates");
        d.uvs.emplace_back(m.mTextureCoords[0][v].x, m.mTextureCoords[0][v].y);
      }
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f)
      face(d, m.mFaces[f], m.mNumVertices, where, f);
    d.faces = m.mNumFaces;
    if (!m.HasNormals())
      d.first_corner_without_normal = where;
    if (ply_ && m.HasVertexColors(0))
      colour_materials(d, m);
    else if (!ply_ && m.mMaterialIndex < materials_.size()) {
      d.materials.push_back(materials_[m.mMaterialIndex]);
      d.tri_material.assign(d.triangles.size(), 0);
    } else
      d.tri_material.assign(d.triangles.size(), MeshData::kDefaultMaterial);
    return d;
  }

  void face(MeshData& d, const aiFace& face, unsigned vertices, const std::string& where, unsigned f) const {
    for (unsigned k = 0; k < face.mNumIndices; ++k)
      if (face.mIndices[k] >= vertices)
        fail(where, "face " + std::to_string(f) + " uses vertex " + std::to_string(face.mIndices[k]) + ", past its " +
                        std::to_string(vertices) + " vertices");
    const std::uint32_t vn = d.normals.empty() ? MeshData::kNoNormal : 0;
    auto corner = [&](unsigned k) {
      const std::uint32_t v = face.mIndices[k];
      return MeshCorner{v, vn == MeshData::kNoNormal ? vn : v};
    };
    for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
      d.triangles.push_back({corner(0), corner(k), corner(k + 1)});
  }

  // Each triangle's colour is the mean of its corners'; equal colours share a
  // material (kd = ka = the colour), quantised to 8 bits per channel, fewer
  // when there would be more than kMaxColourMaterials.
  void colour_materials(MeshData& d, const aiMesh& m) const {
    std::vector<glm::dvec3> colour;
    for (const auto& t : d.triangles) {
      glm::dvec3 c(0.0);
      for (const MeshCorner& k : t) {
        const aiColor4D& a = m.mColors[0][k.v];
        if (!(std::isfinite(a.r) && std::isfinite(a.g) && std::isfinite(a.b)))
          fail(mesh_name(m, 0), "vertex " + std::to_string(k.v) + " has a non-finite colour");
        c += glm::clamp(glm::dvec3(a.r, a.g, a.b), 0.0, 1.0) / 3.0;
      }
      colour.push_back(c);
    }
    for (int bits = 8;; --bits) {
      const double levels = double((1 << bits) - 1);
      std::map<std::uint32_t, std::uint32_t> index;
      std::vector<std::uint32_t> tri;
      for (const glm::dvec3& c : colour) {
        const glm::uvec3 q(glm::round(c * levels));
        const std::uint32_t key = (q.r << 16) | (q.g << 8) | q.b;
        tri.push_back(index.emplace(key, std::uint32_t(index.size())).first->second);
      }
      if (index.size() > kMaxColourMaterials && bits > 1)
        continue;
      d.materials.resize(index.size());
      for (const auto& [key, i] : index) {
        Material& mat = d.materials[i];
        mat.kd = mat.ka = glm::vec3(glm::dvec3(key >> 16, (key >> 8) & 255, key & 255) / levels);
        char name[32];
        std::snprintf(name, sizeof name, ":colour %u/%u/%u", key >> 16, (key >> 8) & 255, key & 255);
        mat.name = out_.label + name;
      }
      d.tri_material = std::move(tri);
      return;
    }
  }

  Material material(const aiMaterial& a, unsigned index) {
    for (int t = aiTextureType_DIFFUSE; t <= AI_TEXTURE_TYPE_MAX; ++t)
      for (unsigned i = 0; i < a.GetTextureCount(aiTextureType(t)); ++i) {
        aiString path;
        a.GetTexture(aiTextureType(t), i, &path);
        textures_.insert(path.C_Str()); // glTF's base colour map is listed as DIFFUSE and BASE_COLOR
      }
    Material m;
    aiString name;
    std::string n = a.Get(AI_MATKEY_NAME, name) == AI_SUCCESS ? name.C_Str() : "";
    if (n.empty() || !names_.insert(n).second) // unnamed or named twice: the index makes it unique
      n += (n.empty() ? "" : " ") + std::string("(material ") + std::to_string(index) + ")";
    m.name = out_.label + ":" + n;
    texture_maps(a, n, m.maps);
    float metallic = 1, roughness = 1;
    aiColor4D base(1, 1, 1, 1);
    if (a.Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS) {
      a.Get(AI_MATKEY_BASE_COLOR, base);
      a.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness);
      metallic_roughness(m, base, metallic, roughness);
    } else
      classic_phong(a, m, base);
    aiColor3D ke(0, 0, 0);
    a.Get(AI_MATKEY_COLOR_EMISSIVE, ke);
    float strength = 1;
    a.Get(AI_MATKEY_EMISSIVE_INTENSITY, strength);
    m.ke = glm::vec3(ke.r, ke.g, ke.b) * strength;
    alpha(a, base.a, m);
    check_finite(m);
    m.ka = glm::clamp(m.ka, 0.0f, 1.0f);
    m.kd = glm::clamp(m.kd, 0.0f, 1.0f);
    m.ks = glm::clamp(m.ks, 0.0f, 1.0f);
    m.ke = glm::clamp(m.ke, 0.0f, 1.0f);
    return m;
  }

  // The base colour (glTF; diffuse otherwise) and emissive maps of texture
  // coordinate set 0, from files beside the model; the other maps, and
  // textures embedded in the file, stay in textures_ (the warning names them).
  void texture_maps(const aiMaterial& a, const std::string& name, MaterialMaps& maps) {
    std::set<std::string> tried; // glTF's base colour map is listed as BASE_COLOR and DIFFUSE
    auto take = [&](aiTextureType type, const char* what, std::shared_ptr<const TextureImage>& out) {
      aiString path;
      aiTextureMapMode mode[2] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
      if (out || a.GetTexture(type, 0, &path, nullptr, nullptr, nullptr, nullptr, mode) != AI_SUCCESS ||
          path.C_Str()[0] == '*' || path.length == 0)
        return;
      if (!tried.insert(path.C_Str()).second)
        return;
      const fs::path file = dir_ / texture_path(path.C_Str());
      used_textures_.insert(path.C_Str());
      try {
        out = load_texture(file, TextureRole::colour, out_.label, "material " + quote(name) + " " + what + " map");
      } catch (const SceneError& e) { // a model's broken texture reference: its factors still render
        out_.warnings.push_back(std::string(e.what()) + "; the material renders without it");
        return;
      }
      texture_files_.push_back(file);
      maps.wrap = mode[0] == aiTextureMapMode_Clamp    ? TextureWrap::clamp
                  : mode[0] == aiTextureMapMode_Mirror ? TextureWrap::mirror
                                                       : TextureWrap::repeat;
    };
    take(aiTextureType_BASE_COLOR, "base colour", maps.kd);
    take(aiTextureType_DIFFUSE, "diffuse", maps.kd);
    take(aiTextureType_EMISSIVE, "emissive", maps.ke);
  }

  // docs/scene-format-extensions.md, "Model files": metals have no diffuse
  // colour and a specular tinted by the base colour; dielectrics reflect 4%.
  static void metallic_roughness(Material& m, const aiColor4D& base, float metallic, float roughness) {
    const glm::vec3 colour(base.r, base.g, base.b);
    const float mt = std::clamp(metallic, 0.0f, 1.0f);
    m.kd = m.ka = colour * (1.0f - mt);
    m.ks = glm::mix(glm::vec3(0.04f), colour, mt);
    // Blinn-Phong exponent of the same lobe width: 2 / alpha^2 - 2 with alpha = roughness^2.
    const double alpha2 = std::pow(std::clamp(double(roughness), 0.0, 1.0), 4.0);
    m.ns = float(std::clamp(alpha2 > 0 ? 2.0 / alpha2 - 2.0 : 1024.0, 1.0, 1024.0));
  }

  // Materials without metallic-roughness factors (glTF's specular-glossiness
  // extension, PLY's default): assimp's Phong colours as they are.
  static void classic_phong(const aiMaterial& a, Material& m, aiColor4D& base) {
    aiColor4D kd(0.8f, 0.8f, 0.8f, 1), ks(0, 0, 0, 1);
    a.Get(AI_MATKEY_COLOR_DIFFUSE, kd);
    a.Get(AI_MATKEY_COLOR_SPECULAR, ks);
    float ns = 32;
    a.Get(AI_MATKEY_SHININESS, ns);
    m.kd = m.ka = glm::vec3(kd.r, kd.g, kd.b);
    m.ks = glm::vec3(ks.r, ks.g, ks.b);
    m.ns = std::clamp(ns, 0.0f, 1024.0f);
    base = kd;
  }

  // OPAQUE ignores the base alpha; BLEND blends with it; MASK is a cut-out:
  // drawn opaque, samples where base alpha * the base colour map's alpha <
  // the cutoff are discarded (the map's alpha channel serves as map_d).
  static void alpha(const aiMaterial& a, float base_alpha, Material& m) {
    aiString mode;
    if (a.Get(AI_MATKEY_GLTF_ALPHAMODE, mode) != AI_SUCCESS || std::strcmp(mode.C_Str(), "OPAQUE") == 0) {
      m.alpha = 1.0f;
      return;
    }
    m.alpha = std::clamp(base_alpha, 0.0f, 1.0f);
    if (std::strcmp(mode.C_Str(), "MASK") != 0)
      return;
    m.alpha_mode = AlphaMode::mask;
    float cutoff = 0.5f;
    a.Get(AI_MATKEY_GLTF_ALPHACUTOFF, cutoff);
    // glTF allows 0 (keep everything) and values above 1; the mask's range is (0, 1].
    m.alpha_cutoff = std::isfinite(cutoff) ? std::clamp(cutoff, 1e-6f, 1.0f) : 0.5f;
    m.maps.d = m.maps.kd;
  }

  void check_finite(const Material& m) const {
    const float v[] = {m.kd.r, m.kd.g, m.kd.b, m.ks.r, m.ks.g, m.ks.b, m.ke.r, m.ke.g, m.ke.b, m.ns, m.alpha};
    if (!std::all_of(std::begin(v), std::end(v), [](float x) { return std::isfinite(x); }))
      fail("material " + quote(m.name), "has a non-finite factor");
  }

  // The default scene's nodes depth first, each with its world transform.
  void walk_nodes() {
    std::vector<std::pair<const aiNode*, glm::dmat4>> stack = {{s_.mRootNode, glm::dmat4(1.0)}};
    while (!stack.empty()) {
      const auto [node, parent] = stack.back();
      stack.pop_back();
      const glm::dmat4 world = parent * to_glm(node->mTransformation);
      world_[node->mName.C_Str()] = world;
      for (unsigned i = 0; i < node->mNumMeshes; ++i)
        if (node->mMeshes[i] < out_.meshes.size())
          out_.instances.push_back({node->mMeshes[i], world});
      for (unsigned i = node->mNumChildren; i-- > 0;)
        stack.emplace_back(node->mChildren[i], world);
    }
  }

  glm::dmat4 world_of(const aiString& name) const {
    const auto it = world_.find(name.C_Str());
    return it == world_.end() ? glm::dmat4(1.0) : it->second;
  }

  void light(const aiLight& l) {
    const glm::dmat4 w = world_of(l.mName);
    Light out;
    out.color = glm::vec3(l.mColorDiffuse.r, l.mColorDiffuse.g, l.mColorDiffuse.b); // colour x intensity
    out.position = glm::dvec3(w * glm::dvec4(to_glm(l.mPosition), 1.0));
    const glm::dvec3 dir = glm::dmat3(w) * to_glm(l.mDirection);
    out.direction = glm::length(dir) > 0 ? glm::normalize(dir) : glm::dvec3(0, 0, -1);
    out.attenuation = {0, 0, 1}; // glTF: inverse square
    switch (l.mType) {
    case aiLightSource_POINT:
      out.type = LightType::point;
      break;
    case aiLightSource_DIRECTIONAL:
      out.type = LightType::directional;
      break;
    case aiLightSource_SPOT:
      out.type = LightType::spot;
      out.cutoff_deg = std::clamp(double(l.mAngleOuterCone) * 180.0 / 3.14159265358979323846, 1e-3, 90.0);
      break;
    default:
      out_.warnings.push_back(out_.label + ": light " + quote(l.mName.C_Str()) +
                              " is of a type glTF's KHR_lights_punctual does not have; it is left out");
      return;
    }
    const double v[] = {out.color.r, out.color.g, out.color.b, out.position.x, out.position.y, out.position.z};
    if (!std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); }))
      fail("light " + quote(l.mName.C_Str()), "has a non-finite colour or position");
    out_.lights.push_back(out);
  }

  // glTF defines a camera by its node alone (looking down the node's -z, y
  // up); assimp 5.2 also copies the node's translation into mPosition, so
  // only the node's transform is used.
  void camera(const aiCamera& c, unsigned index) {
    const glm::dmat4 w = world_of(c.mName);
    ModelCamera out;
    out.name = c.mName.length > 0 ? c.mName.C_Str() : "camera " + std::to_string(index);
    Camera& cam = out.camera;
    cam.eye = glm::dvec3(w * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 look = glm::dmat3(w) * glm::dvec3(0, 0, -1);
    cam.target = cam.eye + (glm::length(look) > 0 ? glm::normalize(look) : glm::dvec3(0, 0, -1));
    cam.up = glm::dmat3(w) * glm::dvec3(0, 1, 0);
    cam.near = c.mClipPlaneNear > 0 ? c.mClipPlaneNear : 0.01;
    // glTF's infinite perspective (no zfar) has no far plane: a wide finite one stands in.
    cam.far = c.mClipPlaneFar > cam.near ? double(c.mClipPlaneFar) : cam.near * 1e5;
    const double aspect = c.mAspect > 0 ? c.mAspect : 1.0;
    if (c.mOrthographicWidth > 0) {
      cam.projection = Projection::orthographic;
      cam.ortho_height = 2.0 * c.mOrthographicWidth / aspect;
    } else // assimp 5.2 stores yfov * aspectRatio
      cam.fov_y_deg = c.mHorizontalFOV / aspect * 180.0 / 3.14159265358979323846;
    const double v[] = {cam.eye.x, cam.eye.y, cam.eye.z, cam.target.x, cam.target.y, cam.target.z, cam.fov_y_deg};
    if (!std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); }) ||
        !(cam.fov_y_deg > 0 && cam.fov_y_deg < 180))
      fail("camera " + quote(out.name), "has no usable position or field of view (a perspective camera needs yfov "
                                        "and aspectRatio)");
    out_.cameras.push_back(out);
  }

  const aiScene& s_;
  bool ply_;
  ModelFile out_;
  std::vector<Material> materials_;
  std::set<std::string> names_;
  std::map<std::string, glm::dmat4> world_;
  std::set<std::string> textures_;      // the texture maps materials name
  std::set<std::string> used_textures_; // those sampled
  std::vector<fs::path> texture_files_;
  fs::path dir_;
};

std::string first_line(std::string s) {
  s = s.substr(0, s.find('\n'));
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.pop_back();
  return s.empty() ? "unknown error" : s;
}

} // namespace

ModelFile read_model_file(const fs::path& file, const std::string& label, const ReadLimits& limits) {
  Assimp::Importer importer;
  auto* files = new CheckedFiles(file, label, limits);
  importer.SetIOHandler(files); // the importer owns it
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  if (!scene) {
    if (!files->failure.empty())
      throw SceneError(label, "", files->failure);
    throw SceneError(label, "", "cannot be read: " + first_line(importer.GetErrorString()));
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    throw SceneError(label, "", "has no scene to render (no nodes or no meshes)");
  ModelFile out = ModelReader(*scene, label, file.parent_path(), lower_extension(file) == ".ply").read();
  out.files.insert(out.files.begin(), files->read.begin(), files->read.end());
  return out;
}

MeshData flatten_model(const ModelFile& model) {
  MeshData out;
  out.label = model.label;
  out.material_files = model.files;
  out.warnings = model.warnings;
  std::size_t total = 0;
  for (const ModelInstance& inst : model.instances)
    total += model.meshes[inst.mesh].triangles.size();
  if (total > kMaxFlattenedTriangles)
    throw SceneError(model.label, "",
                     "its node instances add up to " + std::to_string(total) + " triangles, over the limit of " +
                         std::to_string(kMaxFlattenedTriangles));
  const bool any_uvs =
      std::any_of(model.meshes.begin(), model.meshes.end(), [](const MeshData& m) { return !m.uvs.empty(); });
  std::map<std::string, std::uint32_t> material_index;
  for (const ModelInstance& inst : model.instances) {
    const MeshData& m = model.meshes[inst.mesh];
    const std::uint32_t base = std::uint32_t(out.positions.size()), normal_base = std::uint32_t(out.normals.size());
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(inst.world)));
    for (const glm::vec3& p : m.positions) {
      const glm::vec3 q(glm::dvec3(inst.world * glm::dvec4(glm::dvec3(p), 1.0)));
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        throw SceneError(model.label, "", "a node transform takes a vertex outside float range");
      out.positions.push_back(q);
    }
    for (const glm::vec3& n : m.normals)
      out.normals.push_back(glm::vec3(normal_matrix * glm::dvec3(n)));
    if (any_uvs)
      m.uvs.empty() ? out.uvs.resize(out.positions.size())
                    : (void)out.uvs.insert(out.uvs.end(), m.uvs.begin(), m.uvs.end());
    std::vector<std::uint32_t> remap;
    for (const Material& mat : m.materials) {
      const auto [it, added] = material_index.emplace(mat.name, std::uint32_t(out.materials.size()));
      if (added)
        out.materials.push_back(mat);
      remap.push_back(it->second);
    }
    const bool mirrored = glm::determinant(glm::dmat3(inst.world)) < 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      std::array<MeshCorner, 3> tri = m.triangles[t];
      for (MeshCorner& c : tri) {
        c.v += base;
        if (c.vn != MeshData::kNoNormal)
          c.vn += normal_base;
      }
      if (mirrored)
        std::swap(tri[1], tri[2]);
      out.triangles.push_back(tri);
      const std::uint32_t mat = m.tri_material[t];
      out.tri_material.push_back(mat == MeshData::kDefaultMaterial ? mat : remap[mat]);
    }
    out.faces += m.faces;
    if (out.first_corner_without_normal.empty())
      out.first_corner_without_normal = m.first_corner_without_normal;
  }
  return out;
}

MeshData load_model_mesh(const fs::path& file, const std::string& label, const ReadLimits& limits) {
  return flatten_model(read_model_file(file, label, limits));
}

} // namespace clr
