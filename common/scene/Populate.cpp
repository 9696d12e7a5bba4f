#include "common/scene/Populate.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "common/math/Random.hpp"
#include "common/nav/Polygon.hpp"
#include "common/scene/SceneError.hpp"

namespace velos::scene {

namespace {

/// Index of the mind named `name`, or of its follower variant (Leader Follow and Cohesion added).
class MindTable {
 public:
  explicit MindTable(const Scene& s) : scene_(s) {}
  std::uint16_t index(const std::string& name, bool follower) {
    const auto key = std::pair{name, follower};
    if (auto it = index_.find(key); it != index_.end()) return it->second;
    crowd::Mind m = scene_.minds.at(name);
    if (follower) {
      crowd::WeightedBehaviour lf{crowd::BehaviourKind::LeaderFollow, 1.0, {}};
      lf.params.distance = 1.0;
      crowd::WeightedBehaviour co{crowd::BehaviourKind::Cohesion, 0.3, {}};
      co.params.radius = 3.0;
      m.behaviours.push_back(lf);
      m.behaviours.push_back(co);
    }
    const auto i = static_cast<std::uint16_t>(minds.size());
    minds.push_back(std::move(m));
    index_[key] = i;
    return i;
  }
  std::vector<crowd::Mind> minds;

 private:
  const Scene& scene_;
  std::map<std::pair<std::string, bool>, std::uint16_t> index_;
};

}  // namespace

Place place_of(const Scene& s, const std::string& name) {
  if (auto it = s.points.find(name); it != s.points.end()) return {it->second.deck, it->second.at, nullptr};
  for (const auto& a : s.topology.areas)
    if (a.name == name) {
      Vec2 c = Vec2::Zero();
      for (const auto& v : a.polygon) c += v;
      return {a.deck, c / static_cast<double>(a.polygon.size()), &a};
    }
  throw std::logic_error("validated scene names an unknown place " + name);
}

namespace {

Vec2 random_in(const Place& p, double spread, SplitMix64& rng) {
  if (p.area) {
    Vec2 lo = p.area->polygon.front(), hi = lo;
    for (const auto& v : p.area->polygon) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    return Vec2(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
  }
  const double r = spread * std::sqrt(rng.uniform());  // uniform over the disc
  const double a = 2.0 * std::numbers::pi * rng.uniform();
  return p.centre + Vec2(r * std::cos(a), r * std::sin(a));
}

double response_time(const World& w, const ResponseSpec& r, SplitMix64& rng) {
  switch (r.kind) {
    case ResponseSpec::Kind::None: return 0.0;
    case ResponseSpec::Kind::Fixed: return r.a;
    case ResponseSpec::Kind::Uniform: return rng.uniform(r.a, r.b);
    case ResponseSpec::Kind::Distribution: return crowd::sample_response_time(*w.demographics->find_response(r.distribution), rng);
  }
  return 0.0;
}

}  // namespace

PopulatedCrowd populate(const Scene& s, const World& w, std::uint64_t seed, double min_spacing) {
  PopulatedCrowd out;
  MindTable minds(s);
  constexpr int kAttemptsPerAgent = 500;
  std::uint32_t next_group = 1;
  for (std::size_t g = 0; g < s.populations.size(); ++g) {
    const scene::Population& pop = s.populations[g];
    const Place start = place_of(s, pop.start);
    const Place target = place_of(s, pop.target);
    SplitMix64 rng(derive_seed(seed, g));
    const std::size_t first = out.crowd.size();
    const int total = pop.count + pop.crew;
    std::vector<std::int32_t> crew_ids;
    std::int32_t family_leader = crowd::kNoLeader;
    std::uint32_t family_group = 0;
    for (int k = 0; k < total; ++k) {
      const bool is_crew = k < pop.crew;  // crew first, so passengers can name them as leaders
      Vec2 p = start.centre;
      bool placed = false;
      for (int attempt = 0; attempt < kAttemptsPerAgent && !placed; ++attempt) {
        p = random_in(start, pop.spread, rng);
        placed = (!start.area || nav::polygon_contains(start.area->polygon, p)) && w.navigation->walkable(start.deck, p, 0.05);
        for (std::size_t j = first; placed && j < out.crowd.size(); ++j)
          placed = (out.crowd.position[j] - p).norm() >= min_spacing;
      }
      if (!placed)
        throw InputError(s.file, pop.where.line, pop.where.column,
                         "population " + pop.name + ": cannot place " + std::to_string(total) + " agents " +
                             std::to_string(min_spacing) + " m apart on the walkable deck at " + pop.start,
                         "a larger spread or start area, or fewer agents");
      crowd::AgentSpec a;
      a.position = p;
      a.deck = start.deck;
      a.goal = target.centre;
      a.goal_deck = target.deck;
      a.max_force = pop.max_force;
      if (pop.demographics) {
        const crowd::Person person = crowd::sample_person(*w.demographics, is_crew, rng);
        a.max_speed = person.flat;
        a.stairs_up_speed = person.stairs_up;
        a.stairs_down_speed = person.stairs_down;
        a.demographic = static_cast<std::uint16_t>(person.group);
      } else {
        a.max_speed = rng.uniform(pop.speed_min, pop.speed_max);
        a.stairs_up_speed = 0.6 * a.max_speed;  // about the IMO tables' ratio of stairs up to flat
        a.stairs_down_speed = 0.75 * a.max_speed;
      }
      a.response_time = response_time(w, pop.response, rng);
      a.seed = rng.next();
      a.role = is_crew ? crowd::AgentRole::Crew : crowd::AgentRole::Passenger;
      const auto id = static_cast<std::int32_t>(out.crowd.size());
      bool follower = false;
      if (is_crew) {
        crew_ids.push_back(id);
        a.group = next_group++;
      } else if (pop.family_size > 1) {
        const int member = (k - pop.crew) % pop.family_size;
        if (member == 0) {
          family_leader = id;
          family_group = next_group++;
        } else {
          a.leader = family_leader;
          follower = true;
        }
        a.group = family_group;
      } else if (!crew_ids.empty()) {
        a.leader = crew_ids[static_cast<std::size_t>(k - pop.crew) % crew_ids.size()];
        a.group = 0;
        follower = true;
      }
      // Everyone of a family or a crew-led group starts responding with its leader.
      if (a.leader != crowd::kNoLeader) a.response_time = out.crowd.response_time[static_cast<std::size_t>(a.leader)];
      a.mind = minds.index(pop.mind, follower);
      out.crowd.add(a);
      out.group_names.push_back(pop.name);
    }
  }
  out.minds = std::move(minds.minds);
  if (out.minds.empty()) out.minds.push_back(s.minds.at("default"));
  return out;
}

}  // namespace velos::scene
