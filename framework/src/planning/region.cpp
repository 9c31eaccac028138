#include <demir/control/cover_region.hpp>
#include <demir/planning/grid_planner.hpp>
#include <demir/planning/region.hpp>

#include <sstream>

namespace demir::planning {

namespace {

std::vector<std::string> zone_ids(const Scenario& s) {
  std::vector<std::string> ids;
  for (const auto& z : s.zones) ids.push_back(z.id);
  return ids;
}

}  // namespace

Region read_region(const Params& relinfo, const std::string& key, const Scenario& scenario) {
  if (!relinfo.has(key)) relinfo.fail("missing required field '" + key + "': a zone id or {center: [x, y], size: [w, h]}");
  const YAML::Node v = relinfo.node()[key];
  Region r;
  if (v.IsScalar()) {
    const std::string id = v.Scalar();
    const Zone* z = scenario.zone(id);
    if (z == nullptr) {
      const std::string near = nearest(id, zone_ids(scenario));
      relinfo.fail(key, "'" + key + "': no zone '" + id + "' in the scenario" +
                            (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
    }
    r.center = z->center;
    r.size = z->size;
  } else if (v.IsMap()) {
    const Params p = relinfo.child(key);
    p.allow({"center", "size"});
    r.center = p.required_vec2("center");
    r.size = p.required_vec2("size");
    if (!(r.size.x() > 0.0 && r.size.y() > 0.0)) p.fail("size", "'size': both extents must be > 0 m");
  } else {
    relinfo.fail(key, "'" + key + "': expected a zone id or {center: [x, y], size: [w, h]}");
  }
  const Vec2 lo = r.center - r.size / 2, hi = r.center + r.size / 2;
  constexpr double eps = 1e-9;
  if (lo.x() < -eps || lo.y() < -eps || hi.x() > scenario.arena.x() + eps || hi.y() > scenario.arena.y() + eps) {
    std::ostringstream msg;
    msg << "'" << key << "': the region [" << lo.x() << ", " << hi.x() << "] x [" << lo.y() << ", " << hi.y()
        << "] m leaves the arena [0, " << scenario.arena.x() << "] x [0, " << scenario.arena.y() << "]";
    relinfo.fail(key, msg.str());
  }
  return r;
}

Region strip(const Region& r, int k, int n) {
  if (n <= 1) return r;
  const double h = r.size.y() / n;
  Region s;
  s.size = {r.size.x(), h};
  s.center = {r.center.x(), r.center.y() - r.size.y() / 2 + h * (k + 0.5)};
  return s;
}

double coverage_length(const Region& r, double lane_width, double margin) {
  return polyline_length(control::CoverRegion::lanes(r.center, r.size, lane_width, margin));
}

}  // namespace demir::planning
