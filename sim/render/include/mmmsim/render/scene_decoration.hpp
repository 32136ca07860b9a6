#pragma once
// World dressing that a kinematic ModelDescription does not carry: textures and materials, a
// floor, a backdrop wall, lights, headlight and rendering quality. It is applied to the MJCF text
// produced by the one MJCF writer (models::writeMjcf), adding elements with tinyxml2; nothing of
// the written model is removed.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mmmsim::render {

struct TextureSpec {
  std::string name;
  std::string builtin = "checker";  ///< MuJoCo builtin: checker, gradient, flat
  std::string type = "2d";          ///< 2d (planes) or cube (other geoms)
  Eigen::Vector3d rgb1{1, 1, 1}, rgb2{0.7, 0.7, 0.7};
  int size_px = 256;
  std::string mark;                 ///< "", "edge", "cross", "random" (MuJoCo's mark attribute)
  double random = 0.01;             ///< fraction of random marks (mark = "random")
  Eigen::Vector3d markrgb{0, 0, 0};
};

struct MaterialSpec {
  std::string name;
  std::string texture;  ///< "" = none
  double texrepeat_u = 1, texrepeat_v = 1;
  bool texuniform = false;
  double specular = 0.1, shininess = 0.1, reflectance = 0;
  Eigen::Vector4d rgba{1, 1, 1, 1};
};

struct PlaneSpec {
  std::string name;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< world direction of the visible side
  double half_x = 5, half_y = 5;                      ///< extent (m)
  /// MuJoCo's size[2]: rendering grid spacing. Every grid cell is drawn as its own quads, so a
  /// fine grid is expensive on software GL (0.05 m on an 16 m floor: ~35 ms per 640×480 frame).
  double grid_spacing_m = 4.0;
  std::string material;
  Eigen::Vector4d rgba{1, 1, 1, 1};
  int group = 2;                                       ///< never collides (contype 0)
};

struct LightSpec {
  Eigen::Vector3d direction{0, 0, -1};  ///< world direction the light travels
  Eigen::Vector3d pos{0, 0, 5};
  double ambient = 0.2, diffuse = 0.6, specular = 0.1;
  bool directional = true;
  bool cast_shadow = false;
};

struct SceneDecoration {
  std::vector<TextureSpec> textures;
  std::vector<MaterialSpec> materials;
  std::vector<PlaneSpec> planes;
  std::vector<LightSpec> lights;
  /// Geoms (by name) that get a material (the geom's own rgba still applies on top).
  std::vector<std::pair<std::string, std::string>> geom_materials;
  /// Geoms (by name) moved to another MuJoCo visual group (e.g. ground-truth markers).
  std::vector<std::pair<std::string, int>> geom_groups;
  double headlight_ambient = 0.1, headlight_diffuse = 0.4, headlight_specular = 0.1;
  int shadow_size = 2048;
  /// Tessellation of spheres, capsules, ellipsoids (0 = MuJoCo's defaults 28 and 16). The flat
  /// facets lie inside the true surface: depth is off by about r·(1 − cos(π/slices)) / cos(incidence).
  int numslices = 0;
  int numstacks = 0;
};

/// The neutral look shared by the model pictures and the viewer: a blue-grey gradient sky box
/// and a grey checker texture for floors.
TextureSpec gradientSkyTexture(const std::string& name);
TextureSpec greyCheckerTexture(const std::string& name);

/// Returns the decorated MJCF text. Throws std::invalid_argument when the input is not MJCF or a
/// named geom does not exist.
std::string decorateMjcf(const std::string& mjcf, const SceneDecoration& decoration);

}  // namespace mmmsim::render
