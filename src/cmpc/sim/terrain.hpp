#pragma once
// Terrain of a scenario (docs/scenarios.md): flat ground plus features composed in
// order, their MuJoCo geometry (MJCF text and heightfield data) and an analytic height query.
//
// - slope:  rises along +x from start_x_m over length_m at angle_deg (negative descends), then
//           stays level. stairs: `steps` steps of rise_m x run_m from start_x_m; with descend a top
//           landing landing_m long then as many steps down; otherwise the top stays level.
//           A feature starts from the height reached by the slope/stairs before it (their
//           contributions add up along x). Each spans width_m centred on y = 0 (default 200 m).
// - debris: `count` boxes with edges uniform in size_m [min, max] and random yaw, dropped on the
//           terrain in region_m [x0, x1, y0, y1]; fixed (static, default) or loose (free bodies).
// - rough:  a seeded smooth random heightfield 0..amplitude_m above the terrain over region_m,
//           tapered to 0 over 0.25 m at its border (meant for level parts of the terrain).
// terrain_height(x, y) covers everything except loose debris (which moves).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cmpc::sim {

enum class TerrainFeatureType { kSlope, kStairs, kDebris, kRough };

struct TerrainFeature {
  TerrainFeatureType type = TerrainFeatureType::kSlope;
  double width_m = 200.0;
  // slope
  double angle_deg = 0.0;
  double start_x_m = 0.0;
  double length_m = 0.0;
  // stairs
  int steps = 0;
  double rise_m = 0.0;
  double run_m = 0.0;
  bool descend = false;
  double landing_m = 1.0;
  // debris and rough
  int count = 0;
  std::array<double, 2> size_m{0.03, 0.10};
  std::array<double, 4> region_m{0.0, 0.0, 0.0, 0.0};  ///< x0, x1, y0, y1
  std::uint64_t seed = 0;
  bool loose = false;
  double amplitude_m = 0.0;
  double cell_m = 0.05;  ///< rough: heightfield grid spacing
  double feature_m = 0.25;  ///< rough: spacing of the random control points (smoothness)
};

struct TerrainSpec {
  double friction = 0.8;
  std::vector<TerrainFeature> features;
};

/// A placed debris box.
struct DebrisBox {
  std::array<double, 3> center_m{};
  std::array<double, 3> half_size_m{};
  double yaw_rad = 0.0;
  bool loose = false;
};

/// A rough patch's heightfield, row-major: data[r * ncol + c] in [0, 1], row r at y0 + r * cell.
struct RoughPatch {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  double base_z_m = 0.0;
  double amplitude_m = 0.0;
  int nrow = 0, ncol = 0;
  std::vector<float> data;
  double height(double x, double y) const;  ///< bilinear; 0 outside
};

/// The terrain of one scenario: geometry generation and the height query.
class Terrain {
 public:
  explicit Terrain(const TerrainSpec& spec);

  /// Terrain height under (x, y) in the world frame (loose debris excluded).
  double height(double x, double y) const;
  /// Height of the slope/stairs profile alone at (x, y).
  double profile_height(double x, double y) const;

  double friction() const { return spec_.friction; }
  const std::vector<DebrisBox>& debris() const { return debris_; }
  const std::vector<RoughPatch>& rough_patches() const { return rough_; }

  /// MJCF <asset> children (heightfields) and <worldbody> children (floor, boxes, debris).
  std::string asset_xml() const;
  std::string world_xml() const;
  /// Name of the MJCF hfield asset of rough patch i (its data are filled after compiling).
  static std::string hfield_name(int i);

 private:
  struct Segment { double x0, x1, h0, h1; };
  std::vector<Segment> band_profile(double half_width_m) const;
  std::string profile_xml() const;

  TerrainSpec spec_;
  std::vector<DebrisBox> debris_;
  std::vector<RoughPatch> rough_;
  double floor_z_m_ = 0.0;
};

/// The terrain height under (x, y), world frame (Terrain::height): what fall detection and the
/// tests use.
inline double terrain_height(const Terrain& terrain, double x, double y) { return terrain.height(x, y); }

}  // namespace cmpc::sim
