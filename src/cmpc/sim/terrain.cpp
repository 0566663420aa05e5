#include "cmpc/sim/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "cmpc/math/types.hpp"
#include "cmpc/sim/mjcf_builder.hpp"
#include "cmpc/math/units.hpp"

namespace cmpc::sim {

namespace {

constexpr double kFarX_m = 100.0;       // the terrain boxes span [-100 m, last feature + 100 m]
constexpr double kPlateThickness_m = 0.05;
constexpr double kRoughTaper_m = 0.25;

bool is_profile(const TerrainFeature& f) {
  return f.type == TerrainFeatureType::kSlope || f.type == TerrainFeatureType::kStairs;
}

/// Height added by one slope or stairs feature at x (right-continuous at stair risers).
double contribution(const TerrainFeature& f, double x) {
  const double s = f.start_x_m;
  if (x < s) return 0.0;
  if (f.type == TerrainFeatureType::kSlope) {
    const double t = std::tan(f.angle_deg * kPi / 180.0);
    return t * (std::min(x, s + f.length_m) - s);
  }
  const double top_start = s + (f.steps - 1) * f.run_m;
  if (x < top_start) return (std::floor((x - s) / f.run_m) + 1.0) * f.rise_m;
  if (!f.descend) return f.steps * f.rise_m;
  const double down_start = top_start + f.landing_m;
  if (x < down_start) return f.steps * f.rise_m;
  const double k = std::floor((x - down_start) / f.run_m) + 1.0;  // risers passed going down
  return std::max(0.0, f.steps - k) * f.rise_m;
}

/// The x positions where a feature's contribution changes slope or jumps.
void breakpoints(const TerrainFeature& f, std::vector<double>& xs) {
  const double s = f.start_x_m;
  xs.push_back(s);
  if (f.type == TerrainFeatureType::kSlope) {
    xs.push_back(s + f.length_m);
    return;
  }
  for (int k = 1; k < f.steps; ++k) xs.push_back(s + k * f.run_m);
  if (!f.descend) return;
  const double down = s + (f.steps - 1) * f.run_m + f.landing_m;
  for (int k = 0; k < f.steps; ++k) xs.push_back(down + k * f.run_m);
}

/// Smooth value noise in [0, 1] over a control grid of spacing `feature_m`.
class ValueNoise {
 public:
  ValueNoise(double x0, double y0, double x1, double y1, double feature_m, std::uint64_t seed)
      : x0_(x0), y0_(y0), step_(feature_m) {
    nx_ = static_cast<int>(std::ceil((x1 - x0) / feature_m)) + 2;
    ny_ = static_cast<int>(std::ceil((y1 - y0) / feature_m)) + 2;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    values_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (double& v : values_) v = u(rng);
  }
  double operator()(double x, double y) const {
    const double gx = (x - x0_) / step_, gy = (y - y0_) / step_;
    const int ix = std::clamp(static_cast<int>(std::floor(gx)), 0, nx_ - 2);
    const int iy = std::clamp(static_cast<int>(std::floor(gy)), 0, ny_ - 2);
    auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
    const double tx = smooth(std::clamp(gx - ix, 0.0, 1.0)), ty = smooth(std::clamp(gy - iy, 0.0, 1.0));
    auto at = [&](int i, int j) { return values_[static_cast<std::size_t>(j) * nx_ + i]; };
    const double a = at(ix, iy) * (1 - tx) + at(ix + 1, iy) * tx;
    const double b = at(ix, iy + 1) * (1 - tx) + at(ix + 1, iy + 1) * tx;
    return a * (1 - ty) + b * ty;
  }

 private:
  double x0_, y0_, step_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> values_;
};

RoughPatch make_rough(const TerrainFeature& f, double base_z) {
  RoughPatch p;
  p.x0 = f.region_m[0];
  p.x1 = f.region_m[1];
  p.y0 = f.region_m[2];
  p.y1 = f.region_m[3];
  p.base_z_m = base_z;
  p.amplitude_m = f.amplitude_m;
  p.ncol = std::max(2, static_cast<int>(std::lround((p.x1 - p.x0) / f.cell_m)) + 1);
  p.nrow = std::max(2, static_cast<int>(std::lround((p.y1 - p.y0) / f.cell_m)) + 1);
  const ValueNoise noise(p.x0, p.y0, p.x1, p.y1, f.feature_m, f.seed);
  p.data.resize(static_cast<std::size_t>(p.nrow) * p.ncol);
  for (int r = 0; r < p.nrow; ++r)
    for (int c = 0; c < p.ncol; ++c) {
      const double x = p.x0 + (p.x1 - p.x0) * c / (p.ncol - 1);
      const double y = p.y0 + (p.y1 - p.y0) * r / (p.nrow - 1);
      const double border = std::min({x - p.x0, p.x1 - x, y - p.y0, p.y1 - y});
      const double taper = std::clamp(border / kRoughTaper_m, 0.0, 1.0);
      p.data[static_cast<std::size_t>(r) * p.ncol + c] = static_cast<float>(taper * noise(x, y));
    }
  return p;
}

std::string box_xml(const std::string& name, double cx, double cy, double cz, double hx, double hy, double hz,
                    double yaw_about_z, double pitch_about_y = 0.0) {
  std::ostringstream s;
  s << "<geom name=\"" << name << "\" class=\"terrain\" type=\"box\" pos=\"" << mjcf_vec(Vec3(cx, cy, cz))
    << "\" size=\"" << mjcf_vec(Vec3(hx, hy, hz)) << "\"";
  if (yaw_about_z != 0.0) s << " axisangle=\"0 0 1 " << mjcf_number(yaw_about_z) << "\"";
  if (pitch_about_y != 0.0) s << " axisangle=\"0 1 0 " << mjcf_number(pitch_about_y) << "\"";
  s << "/>\n";
  return s.str();
}

}  // namespace

double RoughPatch::height(double x, double y) const {
  if (x < x0 || x > x1 || y < y0 || y > y1) return 0.0;
  const double gx = (x - x0) / (x1 - x0) * (ncol - 1), gy = (y - y0) / (y1 - y0) * (nrow - 1);
  const int c = std::min(static_cast<int>(gx), ncol - 2), r = std::min(static_cast<int>(gy), nrow - 2);
  const double tx = gx - c, ty = gy - r;
  auto at = [&](int rr, int cc) { return static_cast<double>(data[static_cast<std::size_t>(rr) * ncol + cc]); };
  const double a = at(r, c) * (1 - tx) + at(r, c + 1) * tx;
  const double b = at(r + 1, c) * (1 - tx) + at(r + 1, c + 1) * tx;
  return amplitude_m * (a * (1 - ty) + b * ty);
}

Terrain::Terrain(const TerrainSpec& spec) : spec_(spec) {
  // floor: the lowest point of the slope/stairs profile (descending terrain goes below 0)
  std::vector<double> xs;
  for (const auto& f : spec_.features)
    if (is_profile(f)) breakpoints(f, xs);
  for (double x : xs)
    for (double dx : {-1e-9, 0.0, 1e-9}) floor_z_m_ = std::min(floor_z_m_, profile_height(x + dx, 0.0));
  for (const auto& f : spec_.features) {
    if (f.type == TerrainFeatureType::kRough) {
      const double cx = 0.5 * (f.region_m[0] + f.region_m[1]), cy = 0.5 * (f.region_m[2] + f.region_m[3]);
      rough_.push_back(make_rough(f, profile_height(cx, cy)));
    }
  }
  // debris last: it is dropped onto whatever lies below it
  for (const auto& f : spec_.features) {
    if (f.type != TerrainFeatureType::kDebris) continue;
    std::mt19937_64 rng(f.seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < f.count; ++i) {
      DebrisBox b;
      const double x = f.region_m[0] + (f.region_m[1] - f.region_m[0]) * u(rng);
      const double y = f.region_m[2] + (f.region_m[3] - f.region_m[2]) * u(rng);
      for (double& h : b.half_size_m) h = 0.5 * (f.size_m[0] + (f.size_m[1] - f.size_m[0]) * u(rng));
      b.yaw_rad = kPi * (2.0 * u(rng) - 1.0);
      b.loose = f.loose;
      b.center_m = {x, y, height(x, y) + b.half_size_m[2]};
      debris_.push_back(b);
    }
  }
}

double Terrain::profile_height(double x, double y) const {
  double h = 0.0;
  for (const auto& f : spec_.features)
    if (is_profile(f) && std::abs(y) <= 0.5 * f.width_m) h += contribution(f, x);
  return h;
}

double Terrain::height(double x, double y) const {
  double h = profile_height(x, y);
  for (const RoughPatch& p : rough_)
    if (x >= p.x0 && x <= p.x1 && y >= p.y0 && y <= p.y1) h = std::max(h, p.base_z_m + p.height(x, y));
  for (const DebrisBox& b : debris_) {
    if (b.loose) continue;
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    const double dx = x - b.center_m[0], dy = y - b.center_m[1];
    const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
    if (std::abs(lx) <= b.half_size_m[0] && std::abs(ly) <= b.half_size_m[1])
      h = std::max(h, b.center_m[2] + b.half_size_m[2]);
  }
  return h;
}

std::vector<Terrain::Segment> Terrain::band_profile(double half_width_m) const {
  std::vector<double> xs;
  double x_end = 0.0;
  for (const auto& f : spec_.features)
    if (is_profile(f) && 0.5 * f.width_m >= half_width_m) breakpoints(f, xs);
  for (double x : xs) x_end = std::max(x_end, x);
  xs.push_back(-kFarX_m);
  xs.push_back(x_end + kFarX_m);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), xs.end());
  auto h = [&](double x) {
    double sum = 0.0;
    for (const auto& f : spec_.features)
      if (is_profile(f) && 0.5 * f.width_m >= half_width_m) sum += contribution(f, x);
    return sum;
  };
  std::vector<Segment> segs;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    // sample just inside the segment (risers sit exactly on its ends), extrapolate to the ends
    const double eps = 1e-9, a = xs[i], b = xs[i + 1];
    const double ha = h(a + eps), hb = h(b - eps), slope = (hb - ha) / (b - a - 2 * eps);
    Segment s{a, b, ha - slope * eps, hb + slope * eps};
    if (!segs.empty() && std::abs(segs.back().h1 - segs.back().h0) < 1e-12 && std::abs(s.h1 - s.h0) < 1e-12 &&
        std::abs(segs.back().h1 - s.h0) < 1e-12)
      segs.back().x1 = s.x1;  // merge level runs
    else
      segs.push_back(s);
  }
  return segs;
}

std::string Terrain::profile_xml() const {
  std::vector<double> half_widths;
  for (const auto& f : spec_.features)
    if (is_profile(f)) half_widths.push_back(0.5 * f.width_m);
  std::sort(half_widths.begin(), half_widths.end());
  half_widths.erase(std::unique(half_widths.begin(), half_widths.end()), half_widths.end());
  const double outer = half_widths.empty() ? 0.0 : half_widths.back();
  if (floor_z_m_ < 0.0) half_widths.push_back(outer + kFarX_m);  // level ground around lowered terrain
  std::ostringstream s;
  int n = 0;
  double inner = 0.0;
  for (std::size_t band = 0; band < half_widths.size(); ++band) {
    const double hw = half_widths[band];
    const std::vector<Segment> segs = band > 0 && hw > outer ? std::vector<Segment>{{-kFarX_m, kFarX_m, 0.0, 0.0}}
                                                             : band_profile(hw);
    // a band is |y| <= hw for the first, hw_prev < |y| <= hw (both sides) for the others
    std::vector<std::pair<double, double>> ys;
    if (band == 0) ys.push_back({0.0, hw});
    else {
      ys.push_back({0.5 * (inner + hw), 0.5 * (hw - inner)});
      ys.push_back({-0.5 * (inner + hw), 0.5 * (hw - inner)});
    }
    for (const auto& [yc, hy] : ys)
      for (std::size_t i = 0; i < segs.size(); ++i) {
        const Segment& g = segs[i];
        const double cx = 0.5 * (g.x0 + g.x1);
        const double low = std::min(g.h0, g.h1);
        // The support box of a segment reaches along x as far as the terrain stays at least as
        // high (a stair tread's box runs under the steps above it), so neighbouring boxes
        // overlap instead of abutting: a foot pressed into the corner at the foot of a riser
        // finds the tread's top face below it, not the seam of two boxes, whose inner faces
        // MuJoCo would take for the nearest surface and let the foot sink between them.
        double x0 = g.x0, x1 = g.x1;
        for (std::size_t j = i; j-- > 0 && std::min(segs[j].h0, segs[j].h1) >= low - 1e-12;) x0 = segs[j].x0;
        for (std::size_t j = i + 1; j < segs.size() && std::min(segs[j].h0, segs[j].h1) >= low - 1e-12; ++j)
          x1 = segs[j].x1;
        if (low - floor_z_m_ > 1e-9)
          s << box_xml("terrain_box" + std::to_string(n++), 0.5 * (x0 + x1), yc, 0.5 * (low + floor_z_m_),
                       0.5 * (x1 - x0), hy, 0.5 * (low - floor_z_m_), 0.0);
        if (std::abs(g.h1 - g.h0) > 1e-12) {  // ramp: an inclined plate whose top is the slope line
          const double theta = std::atan2(g.h1 - g.h0, g.x1 - g.x0);
          const double half_len = 0.5 * std::hypot(g.x1 - g.x0, g.h1 - g.h0);
          const double t = kPlateThickness_m;
          const double cz = 0.5 * (g.h0 + g.h1) - 0.5 * t * std::cos(theta);
          const double cxp = cx + 0.5 * t * std::sin(theta);
          s << box_xml("terrain_ramp" + std::to_string(n++), cxp, yc, cz, half_len, hy, 0.5 * t, 0.0, -theta);
        }
      }
    inner = hw;
  }
  return s.str();
}

std::string Terrain::hfield_name(int i) { return "rough" + std::to_string(i); }

std::string Terrain::asset_xml() const {
  std::ostringstream s;
  for (std::size_t i = 0; i < rough_.size(); ++i) {
    const RoughPatch& p = rough_[i];
    s << "<hfield name=\"" << hfield_name(static_cast<int>(i)) << "\" nrow=\"" << p.nrow << "\" ncol=\"" << p.ncol
      << "\" size=\"" << mjcf_number(0.5 * (p.x1 - p.x0)) << " " << mjcf_number(0.5 * (p.y1 - p.y0)) << " "
      << mjcf_number(std::max(p.amplitude_m, 1e-4)) << " 0.05\"/>\n";
  }
  return s.str();
}

std::string Terrain::world_xml() const {
  std::ostringstream s;
  s << "<geom name=\"floor\" class=\"terrain\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 "
    << mjcf_number(floor_z_m_) << "\" material=\"grid\"/>\n";
  s << profile_xml();
  for (std::size_t i = 0; i < rough_.size(); ++i) {
    const RoughPatch& p = rough_[i];
    // contact bits 2: the feet and loose debris touch heightfields, the trunk box does not (its
    // box-heightfield tests are costly; a trunk that low is a fall by height anyway)
    s << "<geom name=\"rough_geom" << i << "\" class=\"terrain\" contype=\"2\" conaffinity=\"2\" type=\"hfield\" hfield=\""
      << hfield_name(static_cast<int>(i)) << "\" pos=\""
      << mjcf_vec(Vec3(0.5 * (p.x0 + p.x1), 0.5 * (p.y0 + p.y1), p.base_z_m)) << "\"/>\n";
  }
  for (std::size_t i = 0; i < debris_.size(); ++i) {
    const DebrisBox& b = debris_[i];
    const std::string name = "debris" + std::to_string(i);
    if (!b.loose) {
      s << box_xml(name, b.center_m[0], b.center_m[1], b.center_m[2], b.half_size_m[0], b.half_size_m[1],
                   b.half_size_m[2], b.yaw_rad);
      continue;
    }
    const double volume = 8.0 * b.half_size_m[0] * b.half_size_m[1] * b.half_size_m[2];
    s << "<body name=\"" << name << "\" pos=\"" << mjcf_vec(Vec3(b.center_m[0], b.center_m[1], b.center_m[2] + 0.002))
      << "\" axisangle=\"0 0 1 " << mjcf_number(b.yaw_rad) << "\"><freejoint/>"
      << "<geom class=\"terrain\" contype=\"3\" conaffinity=\"3\" type=\"box\" size=\""
      << mjcf_vec(Vec3(b.half_size_m[0], b.half_size_m[1], b.half_size_m[2])) << "\" mass=\""
      << mjcf_number(400.0 * volume) << "\" rgba=\"0.6 0.45 0.3 1\"/></body>\n";
  }
  return s.str();
}

}  // namespace cmpc::sim
